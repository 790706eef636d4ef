# A tiny project that uses an installed llmbt through find_package: CI builds it against the
# install prefix to prove the package works for people who embed llmbt, whole (consumer) or
# its core component alone (consumer_core).
cmake_minimum_required(VERSION 3.25)
project(llmbt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(llmbt 0.1 REQUIRED COMPONENTS core parser reasoning perception render)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE llmbt::llmbt)
add_executable(consumer_core core_main.cpp)
target_link_libraries(consumer_core PRIVATE llmbt::core)
foreach(target consumer consumer_core)
  target_compile_definitions(${target} PRIVATE LLMBT_DATA_DIR="${llmbt_DATA_DIR}")
endforeach()
