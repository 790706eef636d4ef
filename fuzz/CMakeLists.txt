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
add_library(llmbt_readers STATIC
  ${root}/src/common/xml_parse_error.cpp
  ${root}/src/map/semantic_map.cpp ${root}/src/map/map_xml.cpp ${root}/src/map/grounding.cpp
  ${root}/src/map/extents.cpp ${root}/src/map/free_space.cpp
  ${root}/src/atl/atom.cpp ${root}/src/atl/atl.cpp ${root}/src/atl/atl_yaml.cpp
  ${root}/src/atl/grounding.cpp
  ${root}/src/bt/node.cpp ${root}/src/bt/tree.cpp ${root}/src/bt/xml.cpp ${root}/src/bt/text.cpp
  ${root}/src/parser/label.cpp ${root}/src/parser/corpus.cpp ${root}/src/parser/spec.cpp
  ${root}/src/parser/wordpiece.cpp
  ${root}/src/parser/keywords.cpp
  ${root}/src/parser/limits.cpp ${root}/src/parser/keyword_spec.cpp
  ${root}/src/parser/keyword_steps.cpp
  ${root}/src/parser/label_mends.cpp ${root}/src/parser/corrections.cpp ${root}/src/parser/clauses.cpp ${root}/src/parser/step_places.cpp
  ${root}/src/parser/step_reader.cpp ${root}/src/parser/step_grounding.cpp ${root}/src/parser/safetensors.cpp
  ${root}/src/parser/model.cpp ${root}/src/parser/tagger.cpp
  ${root}/src/perception/point_cloud.cpp
  ${root}/src/reasoning/text_filter.cpp ${root}/src/reasoning/json_answer.cpp
  ${root}/src/reasoning/openai_client.cpp)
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
