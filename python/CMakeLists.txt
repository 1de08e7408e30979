# The Python module `taut` (docs/python.md): pybind11 bindings of the library in build/python/taut,
# importable with PYTHONPATH=build/python and installed by cmake --install.
set(PYBIND11_FINDPYTHON ON)
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with python3-numpy (not a pyenv shim)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(TAUT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/taut)
pybind11_add_module(taut_python_core MODULE NO_EXTRAS
  src/module.cpp
  src/bind_link.cpp
  src/bind_runs.cpp
  src/bind_fem.cpp)
set_target_properties(taut_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${TAUT_PYTHON_DIR})
target_link_libraries(taut_python_core PRIVATE taut nlohmann_json::nlohmann_json)
target_compile_definitions(taut_python_core PRIVATE TAUT_VERSION="${PROJECT_VERSION}")
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(taut/${file} ${TAUT_PYTHON_DIR}/${file} COPYONLY)
endforeach()

# Installed where Debian's python3 looks: PREFIX/lib/python3/dist-packages for /usr,
# PREFIX/lib/python3.X/dist-packages otherwise (/usr/local); TAUT_PYTHON_INSTALL_DIR overrides it.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_site lib/python3/dist-packages)
else()
  set(default_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(TAUT_PYTHON_INSTALL_DIR ${default_site} CACHE STRING "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS taut_python_core LIBRARY DESTINATION ${TAUT_PYTHON_INSTALL_DIR}/taut)
install(FILES taut/__init__.py taut/__init__.pyi taut/py.typed DESTINATION ${TAUT_PYTHON_INSTALL_DIR}/taut)
set(TAUT_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for (tests/python)")
