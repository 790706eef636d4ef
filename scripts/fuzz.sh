#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang and runs each for SECONDS (default 60),
# starting from seed corpora made of data/, tests/data/ and fuzz/seeds/. A crash, a leak, a
# sanitizer report or an input slower than 10 s stops that target and fails the script; its
# input is kept in build-fuzz/findings/<target>/ (turn it into a test, then fix it).
#   scripts/fuzz.sh --ci        # CI: a fixed number of inputs per target, seed 1 (repeatable)
#   scripts/fuzz.sh 3600 steps  # one target for an hour (seed LLMBT_FUZZ_SEED, default 1)
set -euo pipefail
cd "$(dirname "$0")/.."
# Inputs per target in CI: about 20-30 s each on this 2-core machine (fuzz_steps runs the
# tagger on every input, about 10 a second).
declare -A ci_runs=([map]=400000 [atl]=40000 [bt_xml]=500000 [cloud]=600000 [steps]=250
                    [chat_reply]=500000)
ci=false
if [ "${1:-}" = "--ci" ]; then
  ci=true
  shift
fi
seconds=60
if ! $ci; then
  seconds=${1:-60}
  shift || true
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(map atl bt_xml cloud steps chat_reply)

cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-fuzz -j"$(nproc)" >/dev/null

# Seeds: every file of its kind the project has, fresh each run (the run's own finds are kept
# in build-fuzz/corpus/<target>/ and grow from run to run).
seeds=build-fuzz/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{map,atl,bt_xml,cloud,steps,chat_reply}
cp data/scenes/*.xml data/eval/parser_maps/*.xml data/examples/*.xml tests/data/maps/*.xml \
  tests/data/perception/*.xml "$seeds/map/"
cp data/atl/*.yaml "$seeds/atl/"
cp data/trees/*.xml fuzz/seeds/bt_xml/*.xml "$seeds/bt_xml/"
cp fuzz/seeds/cloud/* "$seeds/cloud/"
python3 - "$seeds" <<'PY'
import glob, json, sys, yaml
out = sys.argv[1]
n = 0
for path in sorted(glob.glob('data/eval/parser_*.yaml')):
    for item in (yaml.safe_load(open(path)) or {}).get('lists', [])[:12]:
        n += 1
        open(f'{out}/steps/{n:04d}.txt', 'w').write(item['steps'])
        body = {"choices": [{"message": {"role": "assistant", "content": item['steps']}}]}
        open(f'{out}/chat_reply/{n:04d}.json', 'w').write(json.dumps(body))
open(f'{out}/chat_reply/json_steps.json', 'w').write(json.dumps(
    {"choices": [{"message": {"content": '{"steps": ["Pick up the milk.", "Place it on the desk."]}'}}]}))
PY

failed=()
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t"
  if $ci; then
    bound=(-runs="${ci_runs[$t]}" -max_total_time=120)
    rm -rf "build-fuzz/corpus/$t"/*  # the same start every time
    echo "== fuzz_$t: ${ci_runs[$t]} inputs"
  else
    bound=(-max_total_time="$seconds")
    echo "== fuzz_$t: ${seconds} s"
  fi
  if ! build-fuzz/fuzz_$t "build-fuzz/corpus/$t" "$seeds/$t" "${bound[@]}" \
      -seed="${LLMBT_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2560 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$t/" \
      >"build-fuzz/fuzz_$t.log" 2>&1; then
    failed+=("$t")
    tail -n 30 "build-fuzz/fuzz_$t.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "build-fuzz/fuzz_$t.log" | tr '\n' ' '
  echo
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (inputs in build-fuzz/findings/)"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, no finding"
