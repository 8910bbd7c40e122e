file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/labrador/*.cpp)
add_executable(labrador_cli ${app_sources})
set_target_properties(labrador_cli PROPERTIES OUTPUT_NAME labrador RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labrador_cli PRIVATE labrador CLI11::CLI11 labrador_warnings)
# Start-up (README "Performance"): a static executable needs no dynamic loader
# — relocating libstdc++ was most of `labrador check`'s time.
# The sanitizers' runtimes cannot be linked statically, so a sanitizer build
# (CI's build-asan/) links the CLI dynamically.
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

# The same CLI with MPI, linked dynamically (Open MPI loads its transports as
# plugins); the static labrador hands over to it under mpirun or srun.
if(LABRADOR_MPI)
  add_executable(labrador_mpi_cli ${app_sources})
  set_target_properties(labrador_mpi_cli PROPERTIES OUTPUT_NAME labrador-mpi RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(labrador_mpi_cli PRIVATE labrador labrador_mpi CLI11::CLI11 labrador_warnings)
  target_compile_definitions(labrador_mpi_cli PRIVATE LABRADOR_WITH_MPI LABRADOR_VERSION="${PROJECT_VERSION}"
                                                     LABRADOR_GIT_DESCRIBE="${LABRADOR_GIT_DESCRIBE}")
endif()
