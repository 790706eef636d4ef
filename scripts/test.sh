#!/usr/bin/env bash
# The whole test suite, as CI runs it:
#   1. formatting, 2. Release build + tests (warnings are errors), 3. clang-tidy (.clang-tidy),
#   4. the same tests under AddressSanitizer and UndefinedBehaviorSanitizer, 5. install, then
#   build and run the consumer project against the installed package, 6. every fuzz target for
#   a short while.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

echo "== format"
git ls-files -- '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror

echo "== release build and tests"
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== clang-tidy"
scripts/tidy.sh

echo "== sanitizer build and tests"
# The trainer is left out here: libtorch is not built with the sanitizers. Line tables only
# (-g1): the reports name file and line, and the build takes minutes less than with -g.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 \
  -DLLMBT_SANITIZE=ON -DLLMBT_WERROR=ON -DLLMBT_BUILD_BENCHMARKS=OFF -DLLMBT_BUILD_TRAINER=OFF \
  >/dev/null
cmake --build build-sanitize -j"$jobs"
ctest --test-dir build-sanitize --output-on-failure -j"$jobs"

echo "== install and consume"
prefix="$PWD/build/install-check"
rm -rf "$prefix" build/consumer
cmake --install build --prefix "$prefix" >/dev/null
cmake -S tests/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build build/consumer >/dev/null
build/consumer/consumer >/dev/null
build/consumer/consumer_core >/dev/null
# The core component alone pulls in none of the heavy libraries, directly or through llmbt.
if ldd build/consumer/consumer_core | grep -E 'pcl|vtk|curl|gvc|cgraph|rsvg|mujoco|OSMesa'; then
  echo "consumer_core links a library the core component must not need" >&2
  exit 1
fi
"$prefix/bin/llmbt" map check "$prefix/share/llmbt/data/scenes/cargo_sorting.xml" >/dev/null
echo "installed package: components, headers, find_package(llmbt COMPONENTS ...), llmbt and data/ all work"

echo "== fuzz targets (libFuzzer, a fixed number of inputs each, seed 1)"
scripts/fuzz.sh --ci
