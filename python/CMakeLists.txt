# duet's Python module (`import duet`, docs/python.md): pybind11 bindings of the facade
# (duet/duet.h) and of the engine's public calls (milp/), built for Debian's python3.
#
# The package is laid out in the build tree as ${CMAKE_BINARY_DIR}/python/duet
# (__init__.py and the extension _duet*.so), so PYTHONPATH=build/python imports it;
# `cmake --install` puts the same package into DUET_PYTHON_INSTALL_DIR (default
# lib/python3/dist-packages under the prefix, where Debian's python3 looks for
# /usr and /usr/local).
set(DUET_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/duet)

pybind11_add_module(pyduet MODULE NO_EXTRAS
  src/module.cpp
  src/model.cpp
  src/solve.cpp
  src/engine.cpp
)
set_target_properties(pyduet PROPERTIES
  OUTPUT_NAME _duet
  LIBRARY_OUTPUT_DIRECTORY ${DUET_PYTHON_PACKAGE_DIR})
target_link_libraries(pyduet PRIVATE duet_facade)
duet_target_warnings(pyduet)

# The pure-Python part of the package, copied next to the extension.
set(DUET_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/duet/__init__.py)
add_custom_command(TARGET pyduet POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${DUET_PYTHON_SOURCES} ${DUET_PYTHON_PACKAGE_DIR}/
  VERBATIM)

set(DUET_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the duet package, relative to the prefix")
install(TARGETS pyduet LIBRARY DESTINATION ${DUET_PYTHON_INSTALL_DIR}/duet)
install(FILES ${DUET_PYTHON_SOURCES} DESTINATION ${DUET_PYTHON_INSTALL_DIR}/duet)
