# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.19)
project(fdisim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FDISIM_BUILD_TESTS "Build the test suite" ON)
option(FDISIM_BUILD_PROBES "Build the research probe programs beside the tests" OFF)
# libFuzzer targets of the readers and the sample intake (tests/fuzz, tools/run-fuzzers): a
# separate Clang build tree, every target instrumented for coverage, ASan and UBSan.
option(FDISIM_FUZZ "Build the libFuzzer targets (Clang only; tests/fuzz)" OFF)
if(FDISIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FDISIM_FUZZ needs Clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # -O1 -gline-tables-only: the build is part of CI's time; line tables suffice for reports.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # per-launch DDS-Security credentials

include(cmake/fdisim_options.cmake)
include(cmake/fastddsgen.cmake)

# Layers, lowest first (docs/ARCHITECTURE.md): algorithm libraries, then the runtime, the
# configuration, the component adapters, the application and the DDS layer.
add_subdirectory(idl)
add_subdirectory(fields)
add_subdirectory(numerics)
add_subdirectory(model)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(diagnosis)
add_subdirectory(runtime)
add_subdirectory(config)
add_subdirectory(components)
add_subdirectory(app)
add_subdirectory(dds)
add_subdirectory(examples)
include(cmake/fdisim_install.cmake)

if(FDISIM_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
if(FDISIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
