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
# FindHDF5 probes the C library with a C compiler.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
# The CLI is a static executable (start-up, README "Performance"), so HDF5 is
# linked from its archive with the filters it was built with; Debian's
# archive needs no more than these (its curl/crypto parts, the S3 driver,
# are never referenced).
find_library(LABRADOR_HDF5_ARCHIVE NAMES libhdf5.a libhdf5_serial.a HINTS ${HDF5_C_LIBRARY_DIRS} /usr/lib/x86_64-linux-gnu/hdf5/serial)
find_library(LABRADOR_SZ_ARCHIVE NAMES libsz.a)
find_library(LABRADOR_AEC_ARCHIVE NAMES libaec.a)
find_library(LABRADOR_Z_ARCHIVE NAMES libz.a)
if(NOT LABRADOR_HDF5_ARCHIVE OR NOT LABRADOR_SZ_ARCHIVE OR NOT LABRADOR_AEC_ARCHIVE OR NOT LABRADOR_Z_ARCHIVE)
  message(FATAL_ERROR "HDF5's static archive and its filters (libhdf5.a, libsz.a, libaec.a, libz.a) are needed: "
                      "bash scripts/install-deps.sh")
endif()
add_library(labrador_hdf5 INTERFACE)
target_include_directories(labrador_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(labrador_hdf5 INTERFACE ${LABRADOR_HDF5_ARCHIVE} ${LABRADOR_SZ_ARCHIVE} ${LABRADOR_AEC_ARCHIVE}
                      ${LABRADOR_Z_ARCHIVE} ${CMAKE_DL_LIBS} m)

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
