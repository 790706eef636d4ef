# libFuzzer targets for llmbt's readers of outside input (scripts/fuzz.sh builds and runs them).
# A project of its own, built with clang: only the sources the readers need are compiled, with
# the fuzzer's coverage and AddressSanitizer + UndefinedBehaviorSanitizer.
cmake_minimum_required(VERSION 3.25)
project(llmbt_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CURL REQUIRED)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The readers: the main build's component lists (cmake/sources.cmake), less what reads no
# outside input (the world, BTs Update, the planner; reasoning and perception past their readers).
include(${root}/cmake/sources.cmake)
set(readers ${LLMBT_CORE_SOURCES} ${LLMBT_PARSER_SOURCES} ${LLMBT_REASONING_SOURCES}
    src/perception/point_cloud.cpp)
list(FILTER readers EXCLUDE REGEX "^src/(world|update|plan)/")
list(FILTER readers EXCLUDE REGEX "^src/reasoning/(record_replay|prompts|reasoner|offline_writer)")
list(TRANSFORM readers PREPEND "${root}/")
add_library(llmbt_readers STATIC ${readers})
target_include_directories(llmbt_readers PUBLIC ${root}/include)
target_compile_options(llmbt_readers PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link -O1 -g)
target_compile_definitions(llmbt_readers PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1
                           LLMBT_DATA="${root}/data")
target_link_libraries(llmbt_readers PUBLIC tinyxml2::tinyxml2 yaml-cpp nlohmann_json::nlohmann_json
                      Eigen3::Eigen CURL::libcurl)

foreach(target map atl bt_xml cloud steps chat_reply)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE llmbt_readers)
  target_link_options(fuzz_${target} PRIVATE ${sanitizers} -fsanitize=fuzzer)
endforeach()
