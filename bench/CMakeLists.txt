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
