cmake_minimum_required(VERSION 3.25)
project(roadrig VERSION 0.1.0 DESCRIPTION "Deterministic HIL vehicle-dynamics simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROADRIG_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(ROADRIG_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ROADRIG_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Bits matter: every target is built with the same floating-point flags, so that the same inputs
# give the same bits in every process and on every machine. No FMA contraction, no fast-math, no
# -march=native (docs/architecture.md).
add_compile_options(-ffp-contract=off -fno-fast-math)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wcast-align -Wnull-dereference
                    -Wdouble-promotion)
# (C++ only: the Cyclone DDS test reader of tests/security is C)
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor> $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast>
                    $<$<COMPILE_LANGUAGE:CXX>:-Woverloaded-virtual>)
if(ROADRIG_WERROR)
  add_compile_options(-Werror)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Source tree root on the include path: includes read "plant/core/model.h".
set(ROADRIG_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# Version string baked into the binaries (summary files record it).
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE ROADRIG_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT ROADRIG_GIT_VERSION)
  set(ROADRIG_GIT_VERSION "unknown")
endif()

include(GNUInstallDirs)

# Every core is checked pure by the build (roadrig_pure_core).
include(cmake/RoadrigPurity.cmake)

add_subdirectory(config)
add_subdirectory(idl)
add_subdirectory(runtime)
add_subdirectory(plant)
add_subdirectory(road)
add_subdirectory(driver)
add_subdirectory(monitor)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(report)
add_subdirectory(cli)
# install(), the exported package (find_package(roadrig)) and the build tree's data folder.
include(cmake/RoadrigPackage.cmake)

if(ROADRIG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(examples)
  add_subdirectory(tests)
endif()
if(ROADRIG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
