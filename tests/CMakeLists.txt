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
labrador_tests(test_simulation DIRS simulation DEPS labrador_studies)
labrador_tests(test_io DIRS io cli DEPS labrador_io)
labrador_tests(test_studies DIRS studies DEPS labrador_studies)

# `labrador validate` is part of the test command: every validation case must pass.
add_test(NAME validation COMMAND labrador_cli validate -o ${CMAKE_BINARY_DIR}/validation --force -q)
set_tests_properties(validation PROPERTIES LABELS validation TIMEOUT 600)
