# One static library per layer and per paper module; the link graph enforces
# the direction of dependency core <- modules <- simulation <- io <- studies
# <- apps (docs/architecture.md). Each target exports an include root of its
# own in the build tree, build/include/<folder>/, holding only a symbolic link
# to its source folder: a file sees the folders of the targets it links and
# no others, so "wheelset/wheel.hpp" works from vehicle/ upwards while an
# upward include ("simulation/model.hpp" in wheelset/) does not compile
# (tested: tests/CMakeLists.txt, label layering).
function(labrador_layer name dir)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  set(root ${PROJECT_BINARY_DIR}/include/${dir})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${root}/${dir} SYMBOLIC)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${root})
  target_link_libraries(${name} PUBLIC ${L_DEPS} PRIVATE labrador_warnings)
endfunction()

labrador_layer(labrador_core core)
# The paper's modules, each below the one that contains it (§2.1–§2.4).
labrador_layer(labrador_environment environment DEPS labrador_core)
labrador_layer(labrador_driver driver DEPS labrador_core)
labrador_layer(labrador_wheelset wheelset DEPS labrador_environment)
labrador_layer(labrador_vehicle vehicle DEPS labrador_wheelset)
labrador_layer(labrador_train train DEPS labrador_vehicle)
# All five, for what sits above them.
add_library(labrador_modules INTERFACE)
target_link_libraries(labrador_modules INTERFACE labrador_train labrador_driver)

labrador_layer(labrador_simulation simulation DEPS labrador_modules)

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
labrador_layer(labrador_io io DEPS labrador_simulation labrador_toml nlohmann_json::nlohmann_json fmt::fmt-header-only)
target_sources(labrador_io PRIVATE ${embedded_cpp})
target_link_libraries(labrador_io PRIVATE labrador_hdf5)

find_package(Threads REQUIRED)
labrador_layer(labrador_studies studies DEPS labrador_io Threads::Threads)
if(LABRADOR_MPI)
  labrador_layer(labrador_mpi mpi DEPS labrador_studies MPI::MPI_C)
  # The C API only: Open MPI's deprecated C++ bindings need libmpi_cxx.
  target_compile_definitions(labrador_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()

# The library a user links: model, simulation, scenario I/O and studies.
add_library(labrador INTERFACE)
target_link_libraries(labrador INTERFACE labrador_studies)
