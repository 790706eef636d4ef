#!/usr/bin/env bash
# Installs every system dependency of llmbt from Debian 12 packages. Idempotent: packages
# already present are left alone. This is the only install step (README, .ci/run).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libtinyxml2-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libgraphviz-dev fonts-dejavu-core
  # `llmbt map render -o plan.png`: the map's SVG drawn by librsvg
  librsvg2-dev
  libeigen3-dev
  # the reasoning module's language-model client; the tests' mock server (cpp-httplib)
  libcurl4-openssl-dev libcpp-httplib-dev libssl-dev
  # recognition (the perception module): PCL 1.13
  libpcl-dev
  # the tests that open the HTML reports in a headless browser
  chromium
  # the physics world (src/physics): MuJoCo 2.2, its frames drawn off screen through OSMesa
  libmujoco-dev libosmesa6-dev
  # the parser's trainer only (llmbt-train-parser); OpenBLAS, else torch runs ~20x slower
  libtorch-dev libopenblas0-openmp
  # the fuzz targets (scripts/fuzz.sh): clang with libFuzzer and the sanitizers' runtime; the
  # seed corpus is cut out of the YAML evaluation sets
  clang libclang-rt-14-dev python3-yaml
  # scripts/test.sh: the format check and clang-tidy (scripts/tidy.sh)
  clang-format clang-tidy
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -o DPkg::Lock::Timeout=600 -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq -o DPkg::Lock::Timeout=600 "${missing[@]}"
