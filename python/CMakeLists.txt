# The Python module (docs/python.md): the package python/shipman/ (pure Python: result
# classes, pandas tables, matplotlib plots) around the extension shipman._shipman
# (pybind11, src/), which binds the engine library. Both are assembled in
# ${CMAKE_BINARY_DIR}/python/shipman, so that PYTHONPATH=${CMAKE_BINARY_DIR}/python
# imports the package from the build tree (tests/python/ run so); `pip install .`
# (setup.py) builds the same target and installs that directory.
pybind11_add_module(_shipman MODULE
  src/module.cpp
  src/ship_binding.cpp
  src/prediction_binding.cpp
  src/study_binding.cpp
)
target_link_libraries(_shipman PRIVATE shipman_engine shipman_heap_tuning shipman_warnings)
set(SHIPMAN_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/shipman)
set_target_properties(_shipman PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SHIPMAN_PYTHON_PACKAGE_DIR})

file(GLOB SHIPMAN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shipman/*.py)
set(_copies)
foreach(f IN LISTS SHIPMAN_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SHIPMAN_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SHIPMAN_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND _copies ${SHIPMAN_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(shipman_python_files ALL DEPENDS ${_copies})
add_dependencies(_shipman shipman_python_files)
