# The Python module hscot: the package python/hscot (pure Python) plus the compiled extension hscot._hscot built
# here. The build tree gets a complete, importable copy of the package in ${HSCOT_PYTHON_BUILD_DIR}
# (PYTHONPATH=<build>/python); `cmake --install <build> --component python --prefix <site-packages>` installs it
# (scripts/install-python.sh picks the virtual environment or the user site).
set(HSCOT_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "Importable copy of the Python package")

file(GLOB HSCOT_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(hscot_python MODULE ${HSCOT_BINDING_SOURCES})
set_target_properties(hscot_python PROPERTIES
  OUTPUT_NAME _hscot
  LIBRARY_OUTPUT_DIRECTORY ${HSCOT_PYTHON_BUILD_DIR}/hscot)
target_link_libraries(hscot_python PRIVATE hscot::hscot)
hscot_set_warnings(hscot_python)
hscot_precompile_headers(hscot_python <pybind11/pybind11.h> <pybind11/stl.h> <pybind11/eigen.h> <pybind11/numpy.h>)

# The pure-Python files, copied beside the extension whenever they change.
file(GLOB_RECURSE HSCOT_PYTHON_SOURCES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/python
     ${PROJECT_SOURCE_DIR}/python/hscot/*.py ${PROJECT_SOURCE_DIR}/python/hscot/*.pyi
     ${PROJECT_SOURCE_DIR}/python/hscot/py.typed)
set(HSCOT_PYTHON_COPIES)
foreach(file ${HSCOT_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${HSCOT_PYTHON_BUILD_DIR}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/python/${file}
                             ${HSCOT_PYTHON_BUILD_DIR}/${file}
                     DEPENDS ${PROJECT_SOURCE_DIR}/python/${file}
                     COMMENT "Copying python/${file}")
  list(APPEND HSCOT_PYTHON_COPIES ${HSCOT_PYTHON_BUILD_DIR}/${file})
endforeach()
add_custom_target(hscot_python_package ALL DEPENDS ${HSCOT_PYTHON_COPIES})
add_dependencies(hscot_python hscot_python_package)

install(DIRECTORY ${HSCOT_PYTHON_BUILD_DIR}/hscot DESTINATION . COMPONENT python
        PATTERN "__pycache__" EXCLUDE)
