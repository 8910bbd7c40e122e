file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/labrador/*.cpp)
add_executable(labrador_cli ${app_sources})
set_target_properties(labrador_cli PROPERTIES OUTPUT_NAME labrador RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labrador_cli PRIVATE labrador_studies CLI11::CLI11 labrador_warnings)
# Start-up (docs/performance.md): a static executable needs no dynamic loader
# — relocating libstdc++ was most of `labrador check`'s time. What needs
# shared libraries runs in a sibling executable that labrador hands over to:
# labrador-serve (cpp-httplib), labrador-study (the search studies: NLopt,
# pagmo's TBB) and labrador-mpi (Open MPI). The sanitizers' runtimes cannot be
# linked statically, so a sanitizer build (CI's build-asan/) links dynamically.
if(NOT LABRADOR_SANITIZE)
  target_link_options(labrador_cli PRIVATE -static)
endif()

# `labrador --version`: the project version and, where the sources are a git
# checkout, `git describe` of it when CMake was configured.
find_package(Git QUIET)
set(LABRADOR_GIT_DESCRIBE "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE LABRADOR_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
target_compile_definitions(labrador_cli PRIVATE LABRADOR_VERSION="${PROJECT_VERSION}"
                                                LABRADOR_GIT_DESCRIBE="${LABRADOR_GIT_DESCRIBE}")

# `labrador serve` runs labrador-serve, built beside labrador: Debian's
# cpp-httplib is a shared library (with OpenSSL), which would slow every
# other command's start-up.
add_executable(labrador_serve serve/main.cpp)
set_target_properties(labrador_serve PROPERTIES OUTPUT_NAME labrador-serve RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labrador_serve PRIVATE labrador_server labrador_studies CLI11::CLI11 labrador_warnings)
target_compile_definitions(labrador_serve PRIVATE LABRADOR_VERSION="${PROJECT_VERSION}"
                                                  LABRADOR_GIT_DESCRIBE="${LABRADOR_GIT_DESCRIBE}")
# The same CLI with the search studies, which `labrador study` hands
# optimisation and calibration studies to, and with the WSP plug-in host,
# which labrador hands any command on a plug-in scenario to (dlopen needs a
# dynamically linked program).
add_executable(labrador_study_cli ${app_sources})
set_target_properties(labrador_study_cli PROPERTIES OUTPUT_NAME labrador-study RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labrador_study_cli PRIVATE labrador labrador_plugin_host CLI11::CLI11 labrador_warnings)
target_compile_definitions(labrador_study_cli PRIVATE LABRADOR_WITH_SEARCH LABRADOR_WITH_PLUGINS LABRADOR_VERSION="${PROJECT_VERSION}"
                                                      LABRADOR_GIT_DESCRIBE="${LABRADOR_GIT_DESCRIBE}")
# labrador needs them: building labrador builds them too.
add_dependencies(labrador_cli labrador_serve labrador_study_cli)
# The same CLI with MPI (Open MPI loads its transports as plugins, at a cost
# every start-up would pay); labrador hands over to it under mpirun or srun.
if(LABRADOR_MPI)
  add_executable(labrador_mpi_cli ${app_sources})
  set_target_properties(labrador_mpi_cli PROPERTIES OUTPUT_NAME labrador-mpi RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(labrador_mpi_cli PRIVATE labrador labrador_mpi labrador_plugin_host CLI11::CLI11 labrador_warnings)
  target_compile_definitions(labrador_mpi_cli PRIVATE LABRADOR_WITH_MPI LABRADOR_WITH_SEARCH LABRADOR_WITH_PLUGINS LABRADOR_VERSION="${PROJECT_VERSION}"
                                                     LABRADOR_GIT_DESCRIBE="${LABRADOR_GIT_DESCRIBE}")
endif()
