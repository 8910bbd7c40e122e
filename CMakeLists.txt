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

option(LABRADOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (CI: build-asan/)" OFF)

add_library(labrador_warnings INTERFACE)
target_compile_options(labrador_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # g++ 12 reports false -Wrestrict errors inside std::string's operator+ (GCC bug 105329);
  # clang has no such option.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(LABRADOR_WERROR)
  target_compile_options(labrador_warnings INTERFACE -Werror)
endif()

# Every target, tests included, so that a memory or undefined-behaviour error
# anywhere stops the test that reaches it.
if(LABRADOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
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
