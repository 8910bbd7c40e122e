# One static library per layer; the link graph enforces the direction of
# dependency core <- modules <- simulation <- io <- apps (docs/architecture.md).
function(labrador_layer name)
  cmake_parse_arguments(L "" "" "DIRS;DEPS" ${ARGN})
  set(sources)
  foreach(dir IN LISTS L_DIRS)
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${L_DEPS} PRIVATE labrador_warnings)
endfunction()

labrador_layer(labrador_core DIRS core)
labrador_layer(labrador_modules DIRS environment train vehicle wheelset driver DEPS labrador_core)
labrador_layer(labrador_simulation DIRS simulation DEPS labrador_modules)

# Scenario library files are compiled into the binary so the built-in default
# scenario and presets need no installed data (io/embedded_files.cpp).
file(GLOB_RECURSE scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_cpp} -DROOT=${PROJECT_SOURCE_DIR}/scenarios
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${scenario_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the scenario library")
# Start-up (README "Performance"): toml++ and fmt are compiled into labrador
# rather than loaded as shared libraries — resolving their symbols was most of
# the dynamic loader's time, itself most of `labrador check`. toml++'s
# implementation is compiled once, in io/toml_implementation.cpp.
add_library(labrador_toml INTERFACE)
target_include_directories(labrador_toml INTERFACE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(labrador_toml INTERFACE TOML_HEADER_ONLY=0)
labrador_layer(labrador_io DIRS io DEPS labrador_simulation labrador_toml nlohmann_json::nlohmann_json fmt::fmt-header-only)
target_sources(labrador_io PRIVATE ${embedded_cpp})
target_link_libraries(labrador_io PRIVATE labrador_hdf5)

find_package(Threads REQUIRED)
labrador_layer(labrador_studies DIRS studies DEPS labrador_io Threads::Threads)

# The library a user links: model, simulation, scenario I/O and studies.
add_library(labrador INTERFACE)
target_link_libraries(labrador INTERFACE labrador_studies)
