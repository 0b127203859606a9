cmake_minimum_required(VERSION 3.20)
project(chainscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHAINSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CHAINSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CHAINSCOPE_BUILD_BENCH "Build the Google Benchmark kernels" ON)
# libFuzzer targets of the input readers (docs/fuzzing.md). Needs clang; builds only
# tests/fuzz/ and the libraries the readers are in (sim/model, sim/scene, sim/io), instrumented
# with ASan+UBSan.
option(CHAINSCOPE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; nothing else is built)" OFF)
if(CHAINSCOPE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CHAINSCOPE_FUZZ=ON needs clang (CC=clang CXX=clang++, e.g. `cmake --preset fuzz`)")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(NOT CHAINSCOPE_FUZZ)
  find_package(Boost 1.74 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
endif()

# Options and warnings shared by every target. -ffp-contract=off keeps results identical
# whatever the compiler fuses, so thread counts and builds agree to the last bit.
# -fno-math-errno and -fno-trapping-math change no value: square roots need not set errno,
# and selections between computed values may be vectorised (sim/contact_lanes.cpp).
add_library(chainscope_options INTERFACE)
target_compile_options(chainscope_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter -ffp-contract=off -fno-math-errno -fno-trapping-math)
if(CHAINSCOPE_SANITIZE)
  target_compile_options(chainscope_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(chainscope_options INTERFACE -fsanitize=address,undefined)
endif()
if(CHAINSCOPE_FUZZ)
  # Coverage for libFuzzer and ASan+UBSan in the project code; the targets add
  # -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt). A UBSan report aborts, so it is a finding.
  target_compile_options(chainscope_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(chainscope_options INTERFACE -fsanitize=address,undefined)
  # The readers' libraries only, not the simulator.
  add_subdirectory(sim/model)
  add_subdirectory(sim/scene)
  add_subdirectory(sim/io)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(sim)
add_subdirectory(graph)
add_subdirectory(tracking)
add_subdirectory(apps)

if(CHAINSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CHAINSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
