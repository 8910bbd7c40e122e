# One static library per layer and per paper module; the link graph enforces
# the direction of dependency core <- modules <- simulation <- io <- studies
# <- apps (docs/architecture.md). Each target exports an include root of its
# own in the build tree, build/include/<folder>/, holding only a symbolic link
# to its source folder: a file sees the folders of the targets it links and
# no others, so "wheelset/wheel.hpp" works from vehicle/ upwards while an
# upward include ("simulation/model.hpp" in wheelset/) does not compile
# (tested: tests/CMakeLists.txt, label layering).
function(labrador_layer name dir)
  cmake_parse_arguments(L "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  foreach(excluded IN LISTS L_EXCLUDE)
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${excluded})
  endforeach()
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
# The plug-in WSP controllers' C ABI (include/labrador/wsp_controller.h), for
# plug-ins as much as for labrador.
target_include_directories(labrador_wheelset PUBLIC ${PROJECT_SOURCE_DIR}/include)
labrador_layer(labrador_vehicle vehicle DEPS labrador_wheelset)
labrador_layer(labrador_train train DEPS labrador_vehicle)
# All five, for what sits above them.
add_library(labrador_modules INTERFACE)
target_link_libraries(labrador_modules INTERFACE labrador_train labrador_driver)

labrador_layer(labrador_simulation simulation DEPS labrador_modules)

# Scenario library files are compiled into the binary so the built-in default
# scenario and presets need no installed data (io/embedded_files.cpp).
file(GLOB_RECURSE scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml
     ${PROJECT_SOURCE_DIR}/scenarios/studies/*.csv)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_cpp} -DROOT=${PROJECT_SOURCE_DIR}/scenarios
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${scenario_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the scenario library")
# Start-up (docs/performance.md): toml++ and fmt are compiled into labrador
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
# Loading WSP plug-ins (dlopen) and guarding their calls: only in the
# dynamically linked programs, labrador-study and the Python module.
labrador_layer(labrador_plugin_host plugin_host DEPS labrador_wheelset ${CMAKE_DL_LIBS} Threads::Threads)
# The search studies, optimisation and calibration (docs/studies.md), are a
# target of their own: NLopt's derivative-free methods and pagmo2's NSGA-II
# need shared libraries (Debian ships NLopt and TBB no other way), which
# would keep the CLI from being linked statically (start-up,
# docs/performance.md); labrador hands these studies to labrador-study.
set(search_sources studies/optimisation.cpp studies/optimisation_nsga2.cpp studies/calibration.cpp)
labrador_layer(labrador_studies studies DEPS labrador_io Threads::Threads EXCLUDE ${search_sources})
# Student's t quantile of a compare study's intervals (Boost.Math, headers only).
find_package(Boost 1.74 REQUIRED)
target_link_libraries(labrador_studies PRIVATE Boost::headers)
add_library(labrador_search STATIC ${search_sources})
target_link_libraries(labrador_search PUBLIC labrador_studies PRIVATE NLopt::nlopt labrador_pagmo labrador_warnings)
if(LABRADOR_MPI)
  labrador_layer(labrador_mpi mpi DEPS labrador_search MPI::MPI_C)
  # The C API only: Open MPI's deprecated C++ bindings need libmpi_cxx.
  target_compile_definitions(labrador_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()

# The library a user links: model, simulation, scenario I/O and studies.
add_library(labrador INTERFACE)
target_link_libraries(labrador INTERFACE labrador_search)

# `labrador serve` (docs/workbench.md): the HTTP API and the page, whose files
# (web/, cmake/web_assets.cmake) are compiled in like the scenario library so
# the server needs no installed files and no network.
include(${PROJECT_SOURCE_DIR}/cmake/web_assets.cmake)
set(web_root ${PROJECT_SOURCE_DIR}/web)
if(EXISTS ${web_root}/package.json AND NOT EXISTS ${web_root}/node_modules/uplot/dist/uPlot.esm.js)
  message(FATAL_ERROR "web/node_modules/uplot is missing (the workbench page's plots): bash scripts/install-deps.sh")
endif()
labrador_web_files(${web_root} web_files)
list(TRANSFORM web_files PREPEND ${web_root}/)
# Re-configure when a file is added to web/ (node_modules/ excepted: not globbed).
file(GLOB web_entries CONFIGURE_DEPENDS LIST_DIRECTORIES true ${web_root}/*)
foreach(entry IN LISTS web_entries)
  if(IS_DIRECTORY ${entry} AND NOT entry MATCHES "/(node_modules|tests)$")
    file(GLOB_RECURSE web_below CONFIGURE_DEPENDS ${entry}/*)
  endif()
endforeach()
set(embedded_web_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_web.cpp)
add_custom_command(
  OUTPUT ${embedded_web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_web_cpp} -DROOT=${web_root} -DKIND=web
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${web_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake ${PROJECT_SOURCE_DIR}/cmake/web_assets.cmake
  COMMENT "Embedding the workbench page")
# HTTP over Boost.Beast and Asio (Debian's libboost-dev, headers only, found
# above), whose parser and streams take the explicit limits and deadlines a
# server open to any web page needs (server/http_server.hpp).
labrador_layer(labrador_server server DEPS labrador_studies Threads::Threads Boost::headers)
target_sources(labrador_server PRIVATE ${embedded_web_cpp})
