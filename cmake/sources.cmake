# The source files of each library component, relative to the source tree's root. The main
# build and the fuzz project (fuzz/CMakeLists.txt) both read this list.
set(LLMBT_CORE_SOURCES
  src/bt/node.cpp src/bt/tree.cpp src/bt/xml.cpp src/bt/dot.cpp src/bt/text.cpp
  src/map/semantic_map.cpp src/map/map_xml.cpp src/map/grounding.cpp src/map/extents.cpp
  src/map/free_space.cpp
  src/common/xml_parse_error.cpp
  src/atl/atom.cpp src/atl/atl.cpp src/atl/atl_yaml.cpp src/atl/grounding.cpp
  src/world/simulator.cpp src/world/geometry.cpp src/world/disturbance.cpp src/world/spots.cpp
  src/world/callback_world.cpp
  src/update/expand.cpp src/update/update_loop.cpp src/update/lookahead.cpp
  src/update/circles.cpp src/update/trace.cpp
  src/plan/applicable.cpp src/plan/search.cpp)
set(LLMBT_RENDER_SOURCES
  src/render/graphviz.cpp src/render/html.cpp src/render/map_picture.cpp src/render/map_views.cpp
  src/render/label_layout.cpp src/render/svg_text.cpp src/render/png_raster.cpp)
set(LLMBT_PARSER_SOURCES
  src/parser/label.cpp src/parser/corpus.cpp src/parser/spec.cpp src/parser/wordpiece.cpp
  src/parser/keywords.cpp src/parser/limits.cpp src/parser/keyword_spec.cpp
  src/parser/keyword_steps.cpp src/parser/label_mends.cpp src/parser/span_mends.cpp src/parser/corrections.cpp
  src/parser/clauses.cpp src/parser/step_places.cpp src/parser/step_reader.cpp
  src/parser/step_grounding.cpp src/parser/safetensors.cpp src/parser/model.cpp
  src/parser/tagger.cpp src/parser/evaluation.cpp)
set(LLMBT_REASONING_SOURCES
  src/reasoning/text_filter.cpp src/reasoning/json_answer.cpp src/reasoning/openai_client.cpp
  src/reasoning/record_replay.cpp src/reasoning/prompts.cpp src/reasoning/reasoner.cpp
  src/reasoning/offline_writer.cpp)
set(LLMBT_PERCEPTION_SOURCES
  src/perception/point_cloud.cpp src/perception/catalog.cpp src/perception/camera.cpp
  src/perception/recognizer.cpp src/perception/plane_survey.cpp src/perception/scene_sampler.cpp
  src/perception/evaluation.cpp src/perception/tracker.cpp src/perception/perceiving_world.cpp
  src/perception/perceiving_search.cpp)
set(LLMBT_PHYSICS_SOURCES
  src/physics/scene_model.cpp src/physics/arm.cpp src/physics/mujoco_world.cpp
  src/physics/motions.cpp src/physics/physics_config.cpp src/physics/path_search.cpp src/physics/base_route.cpp src/physics/frame_renderer.cpp)
set(LLMBT_PIPELINE_SOURCES
  src/pipeline/resources.cpp src/pipeline/step_writers.cpp src/pipeline/pipeline.cpp)
set(LLMBT_EVAL_SOURCES
  src/eval/suite.cpp src/eval/judge.cpp src/eval/results.cpp src/eval/runner.cpp
  src/eval/text_renderers.cpp src/eval/html_renderer.cpp)
