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
option(LABRADOR_FUZZ "Build the libFuzzer targets of fuzz/: scenario loader, request bodies (clang; run with scripts/fuzz.sh)" OFF)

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

option(LABRADOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (CI: build-asan/)" OFF)

# The Python module (python/, docs/python.md), built where pybind11 and a
# Python with numpy are found. Debian's interpreter is the one
# scripts/install-deps.sh gives numpy and pytest; a python3 earlier on PATH
# (pyenv) may lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
# Not in a sanitizer build: an instrumented extension cannot be loaded into
# Debian's uninstrumented interpreter.
if(Python3_FOUND AND pybind11_FOUND AND NOT LABRADOR_SANITIZE)
  set(labrador_python_default ON)
else()
  set(labrador_python_default OFF)
endif()
option(LABRADOR_PYTHON "Build the Python module (needs pybind11, Python 3 and numpy)" ${labrador_python_default})
if(LABRADOR_PYTHON)
  # The extension is a shared object linking the labrador libraries, so they
  # are compiled as position-independent code. -fno-semantic-interposition
  # keeps GCC inlining and calling them directly, as without -fPIC, so the
  # static CLI's step loop is not slowed by the change.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()
# labrador never reads errno after a math function. Without the errno path
# sqrt is one instruction, and the compiler may move it out of the wheelset loop.
add_compile_options(-fno-math-errno)
# No a·b + c is fused into one FMA, whatever the target (-march=native, or the
# AVX2 wheelset kernel), so that wheelsets side by side (wheelset/lanes.hpp)
# give what one alone gives, to the last bit. GCC fuses by default in C++
# where the target has FMA.
add_compile_options(-ffp-contract=off)

add_library(labrador_warnings INTERFACE)
target_compile_options(labrador_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # g++ 12 reports false -Wrestrict errors inside std::string's operator+ (GCC bug 105329);
  # clang has no such option.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # The wheelset kernel's lanes (wheelset/lanes.hpp) are 32-byte vectors passed
  # only between always-inlined functions, never across a call or a library's ABI.
  -Wno-psabi)
if(LABRADOR_WERROR)
  target_compile_options(labrador_warnings INTERFACE -Werror)
endif()

# Every target, tests included, so that a memory or undefined-behaviour error
# anywhere stops the test that reaches it.
if(LABRADOR_SANITIZE)
  # float-cast-overflow stays recoverable so that .ci/ubsan.supp can silence it
  # in toml++'s formatter alone (its width estimate casts log10 of a float below
  # 1 to size_t); halt_on_error=1 in .ci/run still stops on any other report.
  # C++ only: the C of the WSP plug-ins (examples/, tests/plugins/) is a
  # supplier's code built by the C compiler, which may be another compiler
  # than the sanitized executables' with an ASan runtime of its own.
  add_compile_options(
    "$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined;-fno-sanitize-recover=all;-fsanitize-recover=float-cast-overflow;-fno-omit-frame-pointer>"
  )
  add_link_options("$<$<LINK_LANGUAGE:CXX>:-fsanitize=address,undefined>")
endif()

find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# The optimisation and calibration studies (src/studies/optimisation*).
# pagmo is linked from its archive: only NSGA-II's objects are taken, not the
# shared library's static initialisers for every algorithm and problem (they
# cost 21 M instructions at each start of labrador; README "Performance").
find_package(NLopt REQUIRED)
find_package(Pagmo REQUIRED)
find_package(TBB REQUIRED)
find_library(LABRADOR_PAGMO_ARCHIVE NAMES libpagmo.a)
find_library(LABRADOR_BOOST_SERIALIZATION_ARCHIVE NAMES libboost_serialization.a)
if(NOT LABRADOR_PAGMO_ARCHIVE OR NOT LABRADOR_BOOST_SERIALIZATION_ARCHIVE)
  message(FATAL_ERROR "pagmo's and Boost serialization's archives are needed: bash scripts/install-deps.sh")
endif()
add_library(labrador_pagmo INTERFACE)
target_include_directories(labrador_pagmo SYSTEM INTERFACE $<TARGET_PROPERTY:Pagmo::pagmo,INTERFACE_INCLUDE_DIRECTORIES>
                           $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_features(labrador_pagmo INTERFACE cxx_std_17)
target_link_libraries(labrador_pagmo INTERFACE ${LABRADOR_PAGMO_ARCHIVE} ${LABRADOR_BOOST_SERIALIZATION_ARCHIVE} TBB::tbb
                      Threads::Threads)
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
# A shared object (the Python module) cannot take the archive, which is not
# position-independent code: a target with the property LABRADOR_SHARED_HDF5
# links the shared library instead.
add_library(labrador_hdf5 INTERFACE)
target_include_directories(labrador_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
set(labrador_hdf5_archives ${LABRADOR_HDF5_ARCHIVE} ${LABRADOR_SZ_ARCHIVE} ${LABRADOR_AEC_ARCHIVE} ${LABRADOR_Z_ARCHIVE}
                           ${CMAKE_DL_LIBS} m)
target_link_libraries(labrador_hdf5 INTERFACE
  "$<IF:$<BOOL:$<TARGET_PROPERTY:LABRADOR_SHARED_HDF5>>,${HDF5_C_LIBRARIES},${labrador_hdf5_archives}>")

# labrador-mpi: the CLI with Open MPI, for `mpirun -n N labrador study …`
# (docs/studies.md, "MPI"); Debian libopenmpi-dev and openmpi-bin.
find_package(MPI QUIET COMPONENTS C)
option(LABRADOR_MPI "Build labrador-mpi, which spreads a study's runs over MPI ranks (Open MPI)" ${MPI_C_FOUND})
if(LABRADOR_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "LABRADOR_MPI needs MPI (Debian libopenmpi-dev openmpi-bin: bash scripts/install-deps.sh)")
endif()

add_subdirectory(src)
add_subdirectory(apps)
# The example WSP plug-in and a scenario that uses it, in build/examples/wsp-plugin/.
add_subdirectory(examples/wsp-plugin)
if(LABRADOR_PYTHON)
  add_subdirectory(python)
endif()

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
