file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/labrador/*.cpp)
add_executable(labrador_cli ${app_sources})
set_target_properties(labrador_cli PROPERTIES OUTPUT_NAME labrador RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(labrador_cli PRIVATE labrador CLI11::CLI11 labrador_warnings)
# Start-up (README "Performance"): a static executable needs no dynamic loader
# — relocating libstdc++ was most of `labrador check`'s time.
target_link_options(labrador_cli PRIVATE -static)
