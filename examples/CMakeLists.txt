# Small programs that use llmbt's public API, built and run by the test suite.
add_executable(llmbt_example_toy_robot toy_robot.cpp)
target_link_libraries(llmbt_example_toy_robot PRIVATE llmbt::core llmbt_warnings)
add_executable(llmbt_example_request_to_verdict request_to_verdict.cpp)
target_link_libraries(llmbt_example_request_to_verdict PRIVATE llmbt::pipeline llmbt_warnings)
if(LLMBT_BUILD_TESTS)
  add_test(NAME example.toy_robot
           COMMAND llmbt_example_toy_robot ${PROJECT_SOURCE_DIR}/data/examples/toy_robot.yaml)
  set_tests_properties(example.toy_robot PROPERTIES PASS_REGULAR_EXPRESSION "verdict: success")
  # Offline (no LLMBT_LLM_URL): the offline step writer, the Parser and BTs Update with one
  # random disturbance, from the request to a verdict.
  add_test(NAME example.request_to_verdict
           COMMAND llmbt_example_request_to_verdict ${PROJECT_SOURCE_DIR}/data cargo_sorting
                   "Put the blue ball on layer 1." 3)
  set_tests_properties(example.request_to_verdict PROPERTIES
    ENVIRONMENT "LLMBT_LLM_URL="
    PASS_REGULAR_EXPRESSION "goals: On\\(object_3, layer_1\\)\n.*drop: object_3.*verdict: success")
endif()
