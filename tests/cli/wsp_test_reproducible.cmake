# `labrador wsp-test` gives bit-identical wsp-test.csv and report.html with
# 1 thread, 2 threads and 2 MPI ranks (`mpirun -n 2 labrador wsp-test`, which
# hands over to labrador-mpi; docs/wsp.md §4), on valves as fitted.
# Run by CTest (tests/CMakeLists.txt):
#   cmake -DEXE=labrador -DMPIEXEC=mpirun -DWORK=dir -P wsp_test_reproducible.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/train.toml [=[
name = "Class 158 2-car, slip_deceleration, valves as fitted"
[train]
preset = "class158-tare"
all_vehicles.wsp = { enabled = true, controller = "slip_deceleration", valves = { enabled = true } }
[environment]
initial_speed = "90 mph"
brake_demand = { demand = "emergency" }
]=])
# Two runs per low-adhesion case, to keep it short.
file(WRITE ${WORK}/programme.toml [=[
[programme]
runs = 2
]=])
# wsp_test(NAME LAUNCHER… [OPTIONS …]): wsp-test.csv and report.html of `LAUNCHER… wsp-test …` into ${NAME}.
function(wsp_test name)
  cmake_parse_arguments(W "" "" "OPTIONS" ${ARGN})
  execute_process(COMMAND ${W_UNPARSED_ARGUMENTS} wsp-test ${WORK}/train.toml --criteria ${WORK}/programme.toml -q
                          -o ${WORK}/${name} ${W_OPTIONS}
                  RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
  # 4: a case failed its criteria, which is a result like any other here.
  if(NOT code EQUAL 0 AND NOT code EQUAL 4)
    message(FATAL_ERROR "${name}: exit ${code}: ${err}")
  endif()
  file(READ ${WORK}/${name}/wsp-test.csv csv)
  file(READ ${WORK}/${name}/report.html html)
  set(${name}_csv "${csv}" PARENT_SCOPE)
  set(${name}_html "${html}" PARENT_SCOPE)
endfunction()
wsp_test(one ${EXE} OPTIONS -j 1)
wsp_test(two ${EXE} OPTIONS -j 2)
wsp_test(ranks ${MPIEXEC} --allow-run-as-root --oversubscribe -n 2 ${EXE})
string(REGEX MATCHALL "\n[0-9a-z]+-[a-z-]+," rows "${one_csv}")
list(LENGTH rows count)
if(NOT count EQUAL 16)
  message(FATAL_ERROR "1 thread: ${count} cases, expected 16:\n${one_csv}")
endif()
if(NOT one_csv STREQUAL two_csv OR NOT one_html STREQUAL two_html)
  message(FATAL_ERROR "wsp-test.csv or report.html differs between 1 and 2 threads")
endif()
if(NOT one_csv STREQUAL ranks_csv)
  message(FATAL_ERROR "wsp-test.csv differs between 1 thread and 2 MPI ranks:\n${one_csv}\n---\n${ranks_csv}")
endif()
if(NOT one_html STREQUAL ranks_html)
  message(FATAL_ERROR "report.html (its plots) differs between 1 thread and 2 MPI ranks")
endif()
message(STATUS "wsp-test.csv and report.html identical with 1 thread, 2 threads and 2 MPI ranks")
