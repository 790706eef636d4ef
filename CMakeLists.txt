cmake_minimum_required(VERSION 3.25)
project(llmbt VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Robot tasks from plain language with behavior trees that grow at run time")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LLMBT_WERROR "Treat warnings as errors" OFF)
option(LLMBT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LLMBT_BUILD_TESTS "Build the tests" ON)
option(LLMBT_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(GNUInstallDirs)
# The installed executable finds the installed shared library beside it.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_library(llmbt_warnings INTERFACE)
target_compile_options(llmbt_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${LLMBT_WERROR}>:-Werror>
                       # GCC 12 warns falsely on std::string concatenation at -O2 (GCC bug 105651)
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(LLMBT_SANITIZE)
  # -O1: the parser's Eigen forward pass is ~50x slower unoptimised (the usual ASan advice too)
  target_compile_options(llmbt_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
  target_link_options(llmbt_warnings INTERFACE -fsanitize=address,undefined)
  # Under ASan, Eigen stops trusting malloc's alignment and over-allocates by hand; PCL's
  # prebuilt library (no ASan) does not, and Eigen memory crossing between the two would be
  # freed the wrong way. malloc is 16-byte aligned under ASan too, so say so.
  target_compile_definitions(llmbt_warnings INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(PkgConfig REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
# `llmbt map render -o plan.png`: the map's SVG drawn by librsvg (with cairo).
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CURL REQUIRED)
# Recognition. Debian 12's PCL config pulls in VTK, whose targets need MPI's C part found first
# (and FindMPI needs the C language for it).
enable_language(C)
find_package(MPI COMPONENTS C QUIET)
find_package(PCL 1.12 REQUIRED COMPONENTS common filters segmentation sample_consensus search kdtree)
# The physics world: MuJoCo 2.2 (libmujoco-dev), its pictures drawn off screen through OSMesa.
find_package(mujoco 2.2 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# --- the library, in components; each one's dependencies stay private to it -------------------
# core: bt, map, atl, world, update, plan (tinyxml2, yaml-cpp). render: Graphviz. parser: Eigen.
# reasoning: curl. perception: PCL. physics: MuJoCo and OSMesa. pipeline: the four stages joined, with the data folder.
# llmbt::llmbt is all of them.
include(cmake/sources.cmake)
function(llmbt_component name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  list(TRANSFORM arg_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/")
  add_library(llmbt_${name} SHARED ${arg_SOURCES})
  add_library(llmbt::${name} ALIAS llmbt_${name})
  target_include_directories(llmbt_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(llmbt_${name} PUBLIC ${arg_PUBLIC}
                        PRIVATE ${arg_PRIVATE} $<BUILD_INTERFACE:llmbt_warnings>)
  set_target_properties(llmbt_${name} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR})
endfunction()

llmbt_component(core SOURCES ${LLMBT_CORE_SOURCES}
                PRIVATE tinyxml2::tinyxml2 yaml-cpp nlohmann_json::nlohmann_json)
llmbt_component(render SOURCES ${LLMBT_RENDER_SOURCES} PUBLIC llmbt_core
                PRIVATE PkgConfig::GVC PkgConfig::RSVG)
llmbt_component(parser SOURCES ${LLMBT_PARSER_SOURCES} PUBLIC llmbt_core
                PRIVATE yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
llmbt_component(reasoning SOURCES ${LLMBT_REASONING_SOURCES} PUBLIC llmbt_core
                PRIVATE yaml-cpp nlohmann_json::nlohmann_json CURL::libcurl)
llmbt_component(perception SOURCES ${LLMBT_PERCEPTION_SOURCES} PUBLIC llmbt_core
                PRIVATE yaml-cpp Eigen3::Eigen pcl_common pcl_filters pcl_segmentation
                        pcl_sample_consensus pcl_search pcl_kdtree)
# PCL's headers are not warning-clean: read them as system headers.
target_include_directories(llmbt_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(llmbt_perception PRIVATE ${PCL_DEFINITIONS})
llmbt_component(physics SOURCES ${LLMBT_PHYSICS_SOURCES} PUBLIC llmbt_core
                PRIVATE tinyxml2::tinyxml2 yaml-cpp Eigen3::Eigen mujoco::mujoco PkgConfig::OSMESA)
llmbt_component(pipeline SOURCES ${LLMBT_PIPELINE_SOURCES}
                PUBLIC llmbt_core llmbt_parser llmbt_reasoning llmbt_perception llmbt_physics
                PRIVATE yaml-cpp)
llmbt_component(eval SOURCES ${LLMBT_EVAL_SOURCES} PUBLIC llmbt_pipeline llmbt_render
                PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
set(LLMBT_COMPONENTS core render parser reasoning perception physics pipeline eval)

add_library(llmbt INTERFACE)
add_library(llmbt::llmbt ALIAS llmbt)
target_link_libraries(llmbt INTERFACE llmbt_core llmbt_render llmbt_parser llmbt_reasoning
                      llmbt_perception llmbt_physics llmbt_pipeline llmbt_eval)

# --- the command line ---------------------------------------------------------------------------
add_executable(llmbt_cli
  src/app/main.cpp
  src/app/bt_commands.cpp
  src/app/map_commands.cpp
  src/app/files.cpp
  src/app/atl_commands.cpp
  src/app/run_command.cpp
  src/app/filmed_world.cpp
  src/app/run_display.cpp
  src/app/run_outputs.cpp
  src/app/plan_command.cpp
  src/app/parse_commands.cpp
  src/app/parser_eval_command.cpp
  src/app/train_parser_command.cpp
  src/app/reason_command.cpp
  src/app/perception_commands.cpp
  src/app/recognition_eval_command.cpp
  src/app/bench_command.cpp
  src/app/report.cpp
)
set_target_properties(llmbt_cli PROPERTIES OUTPUT_NAME llmbt)
target_compile_definitions(llmbt_cli PRIVATE LLMBT_VERSION="${PROJECT_VERSION}")
target_link_libraries(llmbt_cli PRIVATE llmbt CLI11::CLI11 yaml-cpp llmbt_warnings)
target_include_directories(llmbt_cli PRIVATE src/app)

# --- the parser's trainer: the only part that uses libtorch -----------------------------------
option(LLMBT_BUILD_TRAINER "Build llmbt-train-parser when libtorch is installed" ON)
if(LLMBT_BUILD_TRAINER)
  find_package(Torch QUIET)
  if(Torch_FOUND)
    add_executable(llmbt_train_parser src/parser/train/train_parser.cpp)
    set_target_properties(llmbt_train_parser PROPERTIES OUTPUT_NAME llmbt-train-parser)
    target_link_libraries(llmbt_train_parser PRIVATE llmbt CLI11::CLI11 nlohmann_json::nlohmann_json
                          ${TORCH_LIBRARIES} llmbt_warnings)
    install(TARGETS llmbt_train_parser RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  else()
    message(STATUS "libtorch not found: llmbt-train-parser is not built")
  endif()
endif()

if(LLMBT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)
if(LLMBT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# --- install: library, headers, package config, executable, data ------------------------------
include(CMakePackageConfigHelpers)
list(TRANSFORM LLMBT_COMPONENTS PREPEND llmbt_ OUTPUT_VARIABLE component_targets)
install(TARGETS llmbt ${component_targets} EXPORT llmbtTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS llmbt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/llmbt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/llmbt/data)
install(EXPORT llmbtTargets NAMESPACE llmbt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/llmbt)
string(REPLACE ";" " " LLMBT_COMPONENT_LIST "${LLMBT_COMPONENTS}")
configure_package_config_file(cmake/llmbtConfig.cmake.in
  ${PROJECT_BINARY_DIR}/llmbtConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/llmbt)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/llmbtConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/llmbtConfig.cmake ${PROJECT_BINARY_DIR}/llmbtConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/llmbt)
