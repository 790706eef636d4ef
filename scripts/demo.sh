#!/usr/bin/env bash
# The main demo: builds llmbt, runs the paper's hard case in the simulated cargo scene (on the
# simulator's map, then on what its simulated camera sees, with an HTML report), parses a
# language model's descriptive steps into goals and runs them in the household scene, then goes
# from a spoken request to a finished task (the offline step writer: no model, no network; set
# LLMBT_LLM_URL and LLMBT_LLM_MODEL and pass --llm openai to use a real one), and ends with the
# paper's Tables II and III replayed from a language model's recorded answers.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/llmbt map check data/scenes/cargo_sorting.xml
build/llmbt run --scene cargo_sorting --goals "On(object_1, position_12)" \
  --disturb "obstacle_on:position_12@start:Place" --out out/hard_case
echo "trace and trees (XML, SVG): out/hard_case/"
build/llmbt run --scene cargo_sorting --goals "On(object_1, position_12)" \
  --disturb "obstacle_on:position_12@start:Place" --perception camera \
  --report out/hard_case_camera.html
echo "the same from what the simulated camera sees; a report to open in a browser: out/hard_case_camera.html"
build/llmbt run --scene household_service --steps data/examples/steps_fetch_juice.txt \
  --disturb random --seed 2 --out out/fetch_juice
echo "trace and trees (XML, SVG): out/fetch_juice/"
build/llmbt run --scene household_service --request "Please bring me the milk." --llm offline \
  --disturb random --seed 5 --out out/bring_milk
echo "steps, trace and trees: out/bring_milk/ (reasoning.json holds what the writer answered)"
build/llmbt bench --suite all --replay data/bench/cassette_claude_agent.jsonl \
  --report out/bench.html
echo "Tables II and III from a recorded language model's answers; the report: out/bench.html"
