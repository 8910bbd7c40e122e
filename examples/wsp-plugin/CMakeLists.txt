# An example WSP plug-in (docs/wsp.md "Plug-in controllers"), built by
# labrador's build and standalone:
#   cmake -S examples/wsp-plugin -B build-plugin && cmake --build build-plugin
# gives build-plugin/slip_deceleration_wsp.so, to name in a scenario:
#   [train.all_vehicles.wsp]
#   controller = "plugin"
#   plugin = "build-plugin/slip_deceleration_wsp.so"   # relative to the scenario file
cmake_minimum_required(VERSION 3.20)
project(labrador_wsp_plugin_example C)

# labrador/wsp_controller.h: the header is all a plug-in needs of labrador.
set(LABRADOR_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../include" CACHE PATH "labrador's include/ directory")

add_library(slip_deceleration_wsp MODULE slip_deceleration_wsp.c)
set_target_properties(slip_deceleration_wsp PROPERTIES PREFIX "" C_STANDARD 11 C_VISIBILITY_PRESET hidden)
target_include_directories(slip_deceleration_wsp PRIVATE ${LABRADOR_INCLUDE_DIR})
# Hidden visibility: only the entry symbol (LABRADOR_WSP_EXPORT in the header) is exported.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(slip_deceleration_wsp PRIVATE -Wall -Wextra -Wpedantic)
endif()

# A scenario that uses it, beside it in the build tree (wsp.plugin is relative to the scenario).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/example-wsp-plugin.toml ${CMAKE_CURRENT_BINARY_DIR}/example-wsp-plugin.toml
               COPYONLY)
