# The Python module: app/python/graspgen (a package; its C++ part graspgen._graspgen) with pybind11 from
# Debian. Built into build/python (PYTHONPATH=build/python), installed into
# lib/python3/dist-packages; tests/python (pytest) run by ctest (tests/CMakeLists.txt).
# Debian's interpreter: the apt packages of scripts/setup.sh (pybind11, numpy, pytest, matplotlib)
# belong to it, and a pyenv or venv python3 first in PATH lacks them
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(graspgen_python graspgen_module.cpp grasp_list_bindings.cpp motion_bindings.cpp model_bindings.cpp select_bindings.cpp)
target_link_libraries(graspgen_python PRIVATE graspgen_lib)
set_target_properties(graspgen_python PROPERTIES OUTPUT_NAME _graspgen
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/graspgen)
configure_file(graspgen/__init__.py ${PROJECT_BINARY_DIR}/python/graspgen/__init__.py COPYONLY)
# python3 -m graspgen.export (graspgen export --format dexgraspbench runs it)
configure_file(graspgen/export.py ${PROJECT_BINARY_DIR}/python/graspgen/export.py COPYONLY)
# the interpreter it was built for: `import graspgen` under another one names both (ImportError)
configure_file(graspgen/_build.py.in ${PROJECT_BINARY_DIR}/python/graspgen/_build.py @ONLY)
install(TARGETS graspgen_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/graspgen)
install(FILES graspgen/__init__.py graspgen/export.py ${PROJECT_BINARY_DIR}/python/graspgen/_build.py DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/graspgen)
# for tests/CMakeLists.txt (python_tests)
set(GRASPGEN_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter of the module")
