cmake_minimum_required(VERSION 3.25)
project(labrador VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LABRADOR_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(LABRADOR_TESTS "Build the test suite" ON)
option(LABRADOR_BENCH "Build the benchmarks (bench/; run with scripts/bench.sh)" ON)
option(LABRADOR_FUZZ "Build the libFuzzer target of the scenario loader (clang; run with scripts/fuzz.sh)" OFF)

# The fuzz build instruments every target: coverage for libFuzzer, and
# AddressSanitizer + UndefinedBehaviorSanitizer so that a memory error or UB
# is a finding, not a silent wrong answer.
if(LABRADOR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LABRADOR_FUZZ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(labrador_warnings INTERFACE)
target_compile_options(labrador_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # g++ 12 reports false -Wrestrict errors inside std::string's operator+ (GCC bug 105329).
  -Wno-restrict)
if(LABRADOR_WERROR)
  target_compile_options(labrador_warnings INTERFACE -Werror)
endif()

find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_subdirectory(src)
add_subdirectory(apps)

if(LABRADOR_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(LABRADOR_BENCH)
  add_subdirectory(bench)
endif()

if(LABRADOR_FUZZ)
  add_subdirectory(fuzz)
endif()
