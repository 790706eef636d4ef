#!/usr/bin/env bash
# clang-tidy over llmbt's own sources with the checks in .clang-tidy (bug-prone patterns,
# avoidable copies); any finding fails. Needs the Release build's compile_commands.json:
#   scripts/build.sh && scripts/tidy.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/compile_commands.json ] || { echo "tidy: build/compile_commands.json missing: run scripts/build.sh first" >&2; exit 2; }
# GCC-only warning flags in the compile commands are unknown to clang: not a finding. The
# parser's trainer is left out: clang 14 cannot read libtorch's headers.
run-clang-tidy -p build -quiet -j "$(nproc)" -extra-arg=-Wno-unknown-warning-option \
  "$PWD/src/(app|atl|bt|map|parser/[a-z_]*\.cpp|perception|pipeline|eval|physics|plan|reasoning|render|update|world)" > build/tidy.log 2>&1 || { grep -E "error:|warning:" build/tidy.log | grep -v "warnings generated" >&2; echo "tidy: findings above (build/tidy.log)" >&2; exit 1; }
echo "tidy: no finding in src/"
