cmake_minimum_required(VERSION 3.25)
project(p5sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
# Warnings as errors, as tools/bootstrap builds: a switch that misses a new op stops the build.
option(P5SIM_WERROR "Treat compiler warnings as errors" OFF)
if(P5SIM_WERROR)
  add_compile_options(-Werror)
endif()

# The sanitized build (tools/test's second run, in build-sanitize/) and the fuzzing build
# (tools/fuzz, clang only): everything with AddressSanitizer and UBSan, any finding fatal;
# the fuzzing build adds libFuzzer's coverage and the targets of tests/fuzz.
option(P5SIM_SANITIZE "Build everything under ASan and UBSan" OFF)
option(P5SIM_FUZZ "Build the libFuzzer targets of tests/fuzz under ASan and UBSan" OFF)
if(P5SIM_SANITIZE OR P5SIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(P5SIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CAPSTONE REQUIRED IMPORTED_TARGET capstone)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_program(NASM_EXECUTABLE nasm REQUIRED)

# Where user code is loaded; shared by the CLI, the build-time assembly and the tests.
set(P5SIM_LOAD_ADDRESS 0x00400000)

add_subdirectory(sim)
add_subdirectory(workloads)
add_subdirectory(asm)
add_subdirectory(tools)
if(P5SIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

option(P5SIM_BUILD_TESTS "Build the test suite" ON)
if(P5SIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(P5SIM_BUILD_BENCH "Build the benchmarks" ON)
if(P5SIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
