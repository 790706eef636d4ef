find_package(GTest REQUIRED)
# The tests' mock language-model server (tests/mock_llm_server.hpp).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_executable(llmbt_tests
  bt_tree_test.cpp
  bt_xml_test.cpp
  bt_render_test.cpp
  map_test.cpp
  map_grounding_test.cpp
  free_space_test.cpp
  cli_test.cpp
  atl_test.cpp
  update_test.cpp
  world_test.cpp
  disturbance_test.cpp
  run_test.cpp
  plan_test.cpp
  property_test.cpp
  property_oracle.cpp
  random_world.cpp
  parser_corpus_test.cpp
  parser_wordpiece_test.cpp
  parser_keywords_test.cpp
  parser_context_test.cpp
  parser_model_test.cpp
  parser_cli_test.cpp
  reasoning_test.cpp
  reasoning_cli_test.cpp
  hostile_input_test.cpp
  perception_test.cpp
  perception_cli_test.cpp
  perception_extents_test.cpp
  bench_cli_test.cpp
  eval_test.cpp
  pipeline_test.cpp
  report_browser_test.cpp
  map_render_test.cpp
  frame_renderer_test.cpp
  run_report_test.cpp
  physics_test.cpp
  physics_cli_test.cpp
  path_search_test.cpp
  motions_test.cpp
  ${PROJECT_SOURCE_DIR}/src/app/report.cpp
)
target_link_libraries(llmbt_tests PRIVATE llmbt tinyxml2::tinyxml2 nlohmann_json::nlohmann_json yaml-cpp
                      PkgConfig::HTTPLIB GTest::gtest_main
                      llmbt_warnings)
target_link_libraries(llmbt_tests PRIVATE mujoco::mujoco)
target_compile_definitions(llmbt_tests PRIVATE
  LLMBT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LLMBT_DATA="${PROJECT_SOURCE_DIR}/data"
  LLMBT_EXE="$<TARGET_FILE:llmbt_cli>"
  LLMBT_HAVE_BENCHMARKS=$<BOOL:${LLMBT_BUILD_BENCHMARKS}>)
add_dependencies(llmbt_tests llmbt_cli)
if(LLMBT_BUILD_BENCHMARKS)
  target_compile_definitions(llmbt_tests PRIVATE LLMBT_SPEED_EXE="$<TARGET_FILE:llmbt_speed>")
  add_dependencies(llmbt_tests llmbt_speed)
endif()
include(GoogleTest)
if(LLMBT_SANITIZE)
  set(sanitizer_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
gtest_discover_tests(llmbt_tests PROPERTIES ENVIRONMENT "${sanitizer_env}")

# Training through `llmbt train-parser` on a small corpus: the trainer checks that the Eigen
# forward pass reproduces torch's logits for the model it wrote, and fails otherwise.
if(TARGET llmbt_train_parser)
  add_test(NAME parser.train_smoke
           COMMAND llmbt_cli train-parser --out ${CMAKE_CURRENT_BINARY_DIR}/train_smoke --train 300
                   --dev 50 --epochs 1 --hidden 32 --layers 1 --heads 2 --ffn 64 --threads 1)
endif()
