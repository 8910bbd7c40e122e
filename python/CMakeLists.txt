# The Python package `labrador` (docs/python.md): the compiled extension
# _labrador and the pure-Python layer over it (labrador/__init__.py), laid out
# under build/python/labrador/ so that PYTHONPATH=build/python imports it from
# the build tree, and installed the same way by `cmake --install`.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(labrador_python ${python_sources})
set(labrador_package_dir ${PROJECT_BINARY_DIR}/python/labrador)
set_target_properties(labrador_python PROPERTIES OUTPUT_NAME _labrador LIBRARY_OUTPUT_DIRECTORY ${labrador_package_dir})
target_include_directories(labrador_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(labrador_python PRIVATE labrador labrador_plugin_host Python3::NumPy labrador_warnings)
# HDF5 as a shared library (the CLI's archive is not position-independent).
set_target_properties(labrador_python PROPERTIES LABRADOR_SHARED_HDF5 ON)

# The Python files, copied beside the extension whenever they change.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/labrador/*.py ${CMAKE_CURRENT_SOURCE_DIR}/labrador/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/labrador/py.typed)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${labrador_package_dir}/${name} COPYONLY)
endforeach()

set(LABRADOR_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the labrador package, relative to the prefix")
install(TARGETS labrador_python LIBRARY DESTINATION ${LABRADOR_PYTHON_INSTALL_DIR}/labrador)
install(FILES ${package_files} DESTINATION ${LABRADOR_PYTHON_INSTALL_DIR}/labrador)
