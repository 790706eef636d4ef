#!/usr/bin/env bash
# The main demo: builds llmbt, runs the paper's hard case in the simulated cargo scene, then
# parses a language model's descriptive steps into goals and runs them in the household scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/llmbt map check data/scenes/cargo_sorting.xml
build/llmbt run --scene cargo_sorting --goals "On(object_1, position_12)" \
  --disturb "obstacle_on:position_12@start:Place" --out out/hard_case
echo "trace and trees (XML, SVG): out/hard_case/"
build/llmbt run --scene household_service --steps data/examples/steps_fetch_juice.txt \
  --disturb random --seed 2 --out out/fetch_juice
echo "trace and trees (XML, SVG): out/fetch_juice/"
