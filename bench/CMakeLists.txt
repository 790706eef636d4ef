find_package(benchmark REQUIRED)

# Benchmarks are separate targets, never tests: run them by hand (see README, "Speed").
add_executable(llmbt_bench_tick bench_tick.cpp)
target_link_libraries(llmbt_bench_tick PRIVATE llmbt benchmark::benchmark llmbt_warnings)

add_executable(llmbt_bench_update bench_update.cpp)
target_link_libraries(llmbt_bench_update PRIVATE llmbt benchmark::benchmark llmbt_warnings)
target_compile_definitions(llmbt_bench_update PRIVATE LLMBT_DATA="${PROJECT_SOURCE_DIR}/data")

add_executable(llmbt_bench_parser bench_parser.cpp)
target_link_libraries(llmbt_bench_parser PRIVATE llmbt benchmark::benchmark llmbt_warnings)
target_compile_definitions(llmbt_bench_parser PRIVATE LLMBT_DATA="${PROJECT_SOURCE_DIR}/data")

add_executable(llmbt_bench_perception bench_perception.cpp)
target_link_libraries(llmbt_bench_perception PRIVATE llmbt benchmark::benchmark llmbt_warnings)
target_compile_definitions(llmbt_bench_perception PRIVATE LLMBT_DATA="${PROJECT_SOURCE_DIR}/data")

add_executable(llmbt_bench_world bench_world.cpp)
target_link_libraries(llmbt_bench_world PRIVATE llmbt benchmark::benchmark llmbt_warnings)
target_compile_definitions(llmbt_bench_world PRIVATE LLMBT_DATA="${PROJECT_SOURCE_DIR}/data")

# Not a benchmark: random property cases of BTs Update against the reference planner, as many
# as asked for (`llmbt_property_soak SEED COUNT [--kind fixed|mobile|both]`), from the test
# helpers tests/random_world.* and tests/property_oracle.*.
add_executable(llmbt_property_soak property_soak.cpp ${PROJECT_SOURCE_DIR}/tests/random_world.cpp
               ${PROJECT_SOURCE_DIR}/tests/property_oracle.cpp)
target_include_directories(llmbt_property_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(llmbt_property_soak PRIVATE llmbt llmbt_warnings)
target_compile_definitions(llmbt_property_soak PRIVATE LLMBT_DATA="${PROJECT_SOURCE_DIR}/data")

# The speed suite: every target above, medians of 3, as one table (README, "Speed").
add_executable(llmbt_speed speed.cpp)
target_link_libraries(llmbt_speed PRIVATE nlohmann_json::nlohmann_json llmbt_warnings)
add_dependencies(llmbt_speed llmbt_bench_tick llmbt_bench_update llmbt_bench_parser
                 llmbt_bench_perception llmbt_bench_world)
