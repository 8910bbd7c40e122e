# libFuzzer target for the scenario loader (LABRADOR_FUZZ=ON, clang only;
# the whole build is then instrumented, see the top-level CMakeLists.txt).
add_executable(scenario_loader_fuzz scenario_loader_fuzz.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE labrador_io)
target_link_options(scenario_loader_fuzz PRIVATE -fsanitize=fuzzer)
