# The Python module: the package python/pericontact/ and its C++ core, laid out in
# build/python/pericontact so that PYTHONPATH=build/python imports it from the build tree.

# Debian's interpreter has numpy and matplotlib; another python3 first on PATH may not.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(PERICONTACT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/pericontact)

pybind11_add_module(pericontact_python MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(pericontact_python PRIVATE pericontact::pericontact)
set_target_properties(pericontact_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PERICONTACT_PYTHON_DIR})
target_compile_options(pericontact_python PRIVATE -Wall -Wextra)

# The package's Python files, copied beside the core at every build.
file(GLOB PERICONTACT_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pericontact/*.py)
set(copied)
foreach(source IN LISTS PERICONTACT_PY_SOURCES)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${PERICONTACT_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source}
                             ${PERICONTACT_PYTHON_DIR}/${name}
                     DEPENDS ${source} COMMENT "python/pericontact/${name}")
  list(APPEND copied ${PERICONTACT_PYTHON_DIR}/${name})
endforeach()
add_custom_target(pericontact_python_files ALL DEPENDS ${copied})
add_dependencies(pericontact_python pericontact_python_files)

# `cmake --install`: into the interpreter's dist-packages under the prefix (on the path of
# Debian's python3 for the default prefix /usr/local).
set(PERICONTACT_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE PATH "Where `cmake --install` puts the package pericontact (relative to the prefix)")
install(TARGETS pericontact_python LIBRARY DESTINATION ${PERICONTACT_PYTHON_INSTALL_DIR}/pericontact)
install(FILES ${PERICONTACT_PY_SOURCES} DESTINATION ${PERICONTACT_PYTHON_INSTALL_DIR}/pericontact)
