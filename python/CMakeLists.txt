# The Python front end (issue 31): the pybind11 module `_simchair` on top of
# pipeline/ and the pure-Python package `simchair` around it, assembled in
# build/python/simchair (PYTHONPATH=build/python python3 -c 'import simchair').
# Debian's python3 (/usr/bin/python3) is the one the module is built for:
# numpy, scipy, matplotlib and pytest come from its packages
# (scripts/install-deps.sh), not from a python3 earlier on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)  # pybind11-dev

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: without pybind11's LTO and strip (the layers are not LTO objects; a
# quicker link on the shared two cores).
pybind11_add_module(_simchair MODULE NO_EXTRAS ${sources})
# The static layers' symbols kept inside the module (--exclude-libs): not
# exported, so that the linker binds their calls directly as in the
# executable (exported, every call between them went through the PLT: the
# passage ran ~6 % slower than from the CLI, docs/python.md "Overhead"), and
# no other extension module's Eigen, Ceres or CGAL symbols can interpose.
target_link_options(_simchair PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(_simchair PRIVATE simchair_pipeline tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      simchair_warnings)
set(SIMCHAIR_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set_target_properties(_simchair PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SIMCHAIR_PYTHON_DIR}/simchair)
# The pure-Python files beside the module, copied at every build (cheap), so
# an edit of python/simchair/*.py is in build/python after `cmake --build`.
add_custom_target(simchair_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/simchair ${SIMCHAIR_PYTHON_DIR}/simchair
  COMMENT "simchair Python package in ${SIMCHAIR_PYTHON_DIR}")
add_dependencies(_simchair simchair_python_package)
set(SIMCHAIR_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(SIMCHAIR_PYTHON_DIR ${SIMCHAIR_PYTHON_DIR} PARENT_SCOPE)
