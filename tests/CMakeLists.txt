# tests/ mirrors src/: one GoogleTest executable per layer.
include(GoogleTest)
function(labrador_tests name)
  cmake_parse_arguments(T "" "" "DIRS;DEPS" ${ARGN})
  set(sources)
  foreach(dir IN LISTS T_DIRS)
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  if(sources)
    add_executable(${name} ${sources})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main labrador_warnings)
    target_compile_definitions(${name} PRIVATE LABRADOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "LABRADOR_EXE=$<TARGET_FILE:labrador_cli>")
  endif()
endfunction()

labrador_tests(test_core DIRS core DEPS labrador_core)
labrador_tests(test_modules DIRS environment train vehicle wheelset driver DEPS labrador_modules)
labrador_tests(test_simulation DIRS simulation DEPS labrador_studies labrador_plugin_host)
# The accuracy guard of the default numerics, broken on purpose: its creep
# force scaled by (1 + 5e-3), a physically small change (μ0 0.05 → 0.05025)
# that the guard must refuse. One source file beside test_simulation's.
add_executable(test_numerics_guard_broken ${CMAKE_CURRENT_SOURCE_DIR}/simulation/numerics_guard_test.cpp)
target_link_libraries(test_numerics_guard_broken PRIVATE labrador_studies GTest::gtest GTest::gtest_main
                      labrador_warnings)
target_compile_definitions(test_numerics_guard_broken PRIVATE LABRADOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LABRADOR_GUARD_FORCE_ERROR=5e-3)
add_test(NAME numerics_guard_broken COMMAND test_numerics_guard_broken)
set_tests_properties(numerics_guard_broken PROPERTIES WILL_FAIL TRUE TIMEOUT 600)
labrador_tests(test_io DIRS io cli DEPS labrador_studies labrador_hdf5)
labrador_tests(test_studies DIRS studies DEPS labrador_search)

# WSP plug-ins that misbehave (plugins/faulty_wsp.c), for cli/wsp_plugin_test.cpp,
# and the example plug-in, run through labrador (which hands them to labrador-study).
function(faulty_wsp_plugin name)
  add_library(${name} MODULE plugins/faulty_wsp.c)
  set_target_properties(${name} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  add_dependencies(test_io ${name})
endfunction()
faulty_wsp_plugin(faulty_wsp)
faulty_wsp_plugin(faulty_wsp_abi99 FAULTY_ABI_VERSION=99u)
faulty_wsp_plugin(faulty_wsp_no_entry FAULTY_NO_ENTRY)
faulty_wsp_plugin(faulty_wsp_no_sample FAULTY_NO_SAMPLE)
target_compile_definitions(test_io PRIVATE LABRADOR_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins"
                                           LABRADOR_EXAMPLE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/examples/wsp-plugin")
add_dependencies(test_io slip_deceleration_wsp labrador_study_cli)
# no_allocation_test.cpp steps the example plug-in's scenario.
target_compile_definitions(test_simulation PRIVATE LABRADOR_EXAMPLE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/examples/wsp-plugin")
add_dependencies(test_simulation slip_deceleration_wsp)

# labrador-test-non-finite: the CLI built with a fault (cli/non_finite_fault.hpp)
# that makes every run end non-finite, for the tests of that path (exit 3,
# nothing written). A test build, beside labrador: the shipped one has no such
# path. Only common.cpp differs; the other files compile as labrador's do.
file(GLOB fault_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/labrador/*.cpp)
list(FILTER fault_cli_sources EXCLUDE REGEX "/common\\.cpp$")
get_target_property(fault_cli_definitions labrador_cli COMPILE_DEFINITIONS)
add_library(labrador_fault_common OBJECT ${PROJECT_SOURCE_DIR}/apps/labrador/common.cpp)
target_compile_definitions(labrador_fault_common PRIVATE LABRADOR_TEST_NON_FINITE)
target_include_directories(labrador_fault_common PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(labrador_fault_common PRIVATE labrador_studies CLI11::CLI11 labrador_warnings)
add_executable(labrador_fault_cli ${fault_cli_sources} $<TARGET_OBJECTS:labrador_fault_common>)
set_target_properties(labrador_fault_cli PROPERTIES OUTPUT_NAME labrador-test-non-finite
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labrador_fault_cli PRIVATE labrador_studies CLI11::CLI11 labrador_warnings)
target_compile_definitions(labrador_fault_cli PRIVATE ${fault_cli_definitions})
add_dependencies(test_io labrador_fault_cli)
# The server's tests talk to it through cpp-httplib's client (Debian's
# libcpp-httplib-dev: /usr/include/httplib.h declares, the shared library implements).
find_library(LABRADOR_HTTPLIB NAMES cpp-httplib)
if(NOT LABRADOR_HTTPLIB)
  message(FATAL_ERROR "cpp-httplib (the server tests' client) is missing: bash scripts/install-deps.sh")
endif()
labrador_tests(test_server DIRS server DEPS labrador_server ${LABRADOR_HTTPLIB})

# `labrador validate` is part of the test command: every validation case must pass.
# A report left by a labrador older than the output manifest cannot be replaced
# with --force: the fixture removes it first, so every build tree runs the test.
add_test(NAME validation_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/validation)
set_tests_properties(validation_clean PROPERTIES FIXTURES_SETUP validation_report)
add_test(NAME validation COMMAND labrador_cli validate -o ${CMAKE_BINARY_DIR}/validation --force -q)
set_tests_properties(validation PROPERTIES LABELS validation TIMEOUT 600 FIXTURES_REQUIRED validation_report)

# timeseries.h5 read from Python as docs/cli.md shows, where a Python with h5py and
# pandas is installed (Debian: python3-h5py, python3-pandas; scripts/install-deps.sh).
set(labrador_h5py_python "")
foreach(candidate IN ITEMS python3 /usr/bin/python3)
  unset(python_candidate)  # find_program keeps a variable already set
  find_program(python_candidate NAMES ${candidate} NO_CACHE)
  if(python_candidate)
    execute_process(COMMAND ${python_candidate} -c "import h5py, pandas" RESULT_VARIABLE no_h5py OUTPUT_QUIET ERROR_QUIET)
    if(no_h5py EQUAL 0)
      set(labrador_h5py_python ${python_candidate})
      break()
    endif()
  endif()
endforeach()
if(labrador_h5py_python)
  add_test(NAME hdf5_python COMMAND ${labrador_h5py_python} ${CMAKE_CURRENT_SOURCE_DIR}/cli/read_hdf5.py
           $<TARGET_FILE:labrador_cli>)
  add_test(NAME study_hdf5_python COMMAND ${labrador_h5py_python} ${CMAKE_CURRENT_SOURCE_DIR}/cli/read_runs_hdf5.py
           $<TARGET_FILE:labrador_cli>)
else()
  message(STATUS "No Python with h5py and pandas: the tests reading timeseries.h5 and runs.h5 from Python are skipped")
endif()

# A study's runs.csv is bit-identical with 1 thread, 2 threads and 2 MPI ranks.
if(LABRADOR_MPI)
  add_test(NAME study_reproducible
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:labrador_cli> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_reproducible -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_reproducible.cmake)
  set_tests_properties(study_reproducible PROPERTIES LABELS mpi TIMEOUT 300)
  # SIGTERM to mpirun keeps the runs finished; --resume ends as an uninterrupted study.
  add_test(NAME study_signal_mpi
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:labrador_cli> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_signal_mpi
                   -DLEAF=${PROJECT_SOURCE_DIR}/scenarios/library/class158-leaf-patch.toml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_signal_mpi.cmake)
  set_tests_properties(study_signal_mpi PROPERTIES LABELS mpi TIMEOUT 300)
  # The WSP test programme likewise (docs/wsp.md §4).
  add_test(NAME wsp_test_reproducible
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:labrador_cli> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/wsp_test_reproducible
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/wsp_test_reproducible.cmake)
  set_tests_properties(wsp_test_reproducible PROPERTIES LABELS mpi TIMEOUT 300)
  # Open MPI keeps allocations past MPI_Finalize, which LeakSanitizer would report as the test's.
  if(LABRADOR_SANITIZE)
    set_tests_properties(study_reproducible study_signal_mpi wsp_test_reproducible
                         PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()

# Layering: a file of a module that includes a header of a layer above it must
# not compile. Each probe is built, on its own, with only what its target
# exports, and must fail for want of that header.
function(labrador_upward_include target header)
  string(MAKE_C_IDENTIFIER "${target}_includes_${header}" id)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/layering/${id}.cpp)
  file(WRITE ${probe} "#include \"${header}\"\n")
  add_library(probe_${id} OBJECT EXCLUDE_FROM_ALL ${probe})
  target_link_libraries(probe_${id} PRIVATE ${target})
  add_test(NAME layering.${id} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_${id})
  string(REPLACE "." "\\." pattern "${header}")
  set_tests_properties(layering.${id} PROPERTIES LABELS layering RESOURCE_LOCK build_tree
                       PASS_REGULAR_EXPRESSION "${pattern}.*(No such file|not found)")
endfunction()
labrador_upward_include(labrador_core environment/environment.hpp)
labrador_upward_include(labrador_environment wheelset/wheel.hpp)
labrador_upward_include(labrador_driver environment/environment.hpp)
labrador_upward_include(labrador_wheelset vehicle/vehicle.hpp)
labrador_upward_include(labrador_wheelset simulation/model.hpp)
labrador_upward_include(labrador_vehicle train/train.hpp)
labrador_upward_include(labrador_train simulation/model.hpp)
labrador_upward_include(labrador_simulation io/results.hpp)
labrador_upward_include(labrador_io studies/batch.hpp)

# The Python package's tests (tests/python/), with the interpreter it was built
# for and the package as built (build/python).
if(TARGET labrador_python)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LABRADOR_EXE=$<TARGET_FILE:labrador_cli>;LABRADOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# docs/tutorial.md run as written (tests/docs/tutorial_test.py): its commands
# use the CLI and the Python package, so it needs the package built.
if(TARGET labrador_python)
  add_test(NAME tutorial COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/tutorial_test.py
           ${PROJECT_SOURCE_DIR}/docs/tutorial.md ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_BINARY_DIR})
  set_tests_properties(tutorial PROPERTIES TIMEOUT 600)
endif()

# The workbench page (web/): its pure logic with node's test runner, and the
# page in a real browser (tests/e2e/: starts `labrador serve --port 0`, drives
# Debian's chromium through playwright-core from web/node_modules), where node
# and chromium are installed (scripts/install-deps.sh installs both).
find_program(labrador_node node)
find_program(labrador_chromium NAMES chromium chromium-browser)
if(labrador_node)
  add_test(NAME workbench_logic COMMAND ${labrador_node} --test ${PROJECT_SOURCE_DIR}/web/tests/)
endif()
if(labrador_node AND labrador_chromium)
  add_test(NAME workbench_e2e COMMAND ${labrador_node} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/workbench.test.mjs
           $<TARGET_FILE:labrador_cli> ${CMAKE_BINARY_DIR}/workbench.png ${CMAKE_BINARY_DIR}/compare-panel.png)
  set_tests_properties(workbench_e2e PROPERTIES LABELS e2e TIMEOUT 300 ENVIRONMENT "LABRADOR_CHROMIUM=${labrador_chromium}")
  # docs/tutorial.md's workbench steps, done as it says (tests/e2e/tutorial.mjs).
  add_test(NAME tutorial_workbench COMMAND ${labrador_node} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/tutorial.mjs
           $<TARGET_FILE:labrador_cli> ${CMAKE_BINARY_DIR}/tutorial-workbench.png)
  set_tests_properties(tutorial_workbench PROPERTIES LABELS e2e TIMEOUT 300 ENVIRONMENT "LABRADOR_CHROMIUM=${labrador_chromium}")
  # The workbench as a user meets it: per-vehicle settings, warnings, units,
  # exports, the session and share links, overlaid and list-valued sweeps.
  add_test(NAME workbench_user_e2e COMMAND ${labrador_node} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/workbench-user.test.mjs
           $<TARGET_FILE:labrador_cli> ${CMAKE_BINARY_DIR}/workbench-session.png)
  set_tests_properties(workbench_user_e2e PROPERTIES LABELS e2e TIMEOUT 300 ENVIRONMENT "LABRADOR_CHROMIUM=${labrador_chromium}")
else()
  message(STATUS "No node or no chromium: the workbench's browser test (workbench_e2e) is skipped")
endif()

# The C++ sources keep the style of .clang-format: a change that
# leaves a file unformatted fails here; `clang-format -i FILE` fixes it.
find_program(LABRADOR_CLANG_FORMAT clang-format)
if(LABRADOR_CLANG_FORMAT)
  file(GLOB_RECURSE labrador_formatted CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/apps/*.cpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp ${PROJECT_SOURCE_DIR}/bench/*.cpp
       ${PROJECT_SOURCE_DIR}/bench/*.hpp ${PROJECT_SOURCE_DIR}/python/src/*.cpp ${PROJECT_SOURCE_DIR}/python/src/*.hpp
       ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
  add_test(NAME format COMMAND ${LABRADOR_CLANG_FORMAT} --dry-run --Werror ${labrador_formatted})
endif()
