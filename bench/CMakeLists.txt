# Benchmarks (scripts/bench.sh runs them; not part of ctest's pass/fail, as
# timings on shared machines are noisy).
#   labrador_bench_micro  Google Benchmark: Polach force, one wheelset step, four side by side (also on
#                         the 4-car stop's own lanes), one train step
#   labrador_bench_stop   whole stops of the scenarios in scenarios/benchmark/, one JSON line
#   labrador_bench_outputs  simulation against writing its time series (CSV, HDF5), one JSON line
#   labrador_bench_process  CPU, wall time and page faults of a whole process (start-up), one JSON line
find_package(benchmark REQUIRED)

add_executable(labrador_bench_micro micro_bench.cpp)
target_link_libraries(labrador_bench_micro PRIVATE labrador benchmark::benchmark labrador_warnings)

add_executable(labrador_bench_stop stop_bench.cpp)
target_link_libraries(labrador_bench_stop PRIVATE labrador labrador_warnings)

set_target_properties(labrador_bench_micro labrador_bench_stop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(labrador_bench_outputs output_bench.cpp)
target_link_libraries(labrador_bench_outputs PRIVATE labrador labrador_warnings)
set_target_properties(labrador_bench_outputs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Static, as `labrador` is: its `--exit` is the floor of a static process's start.
add_executable(labrador_bench_process process_bench.cpp)
target_link_libraries(labrador_bench_process PRIVATE labrador_warnings)
set_target_properties(labrador_bench_process PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(NOT LABRADOR_SANITIZE)
  target_link_options(labrador_bench_process PRIVATE -static)
endif()
