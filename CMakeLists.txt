cmake_minimum_required(VERSION 3.22)
project(simchair VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SimchairOptions)

# Every dependency is a Debian 12 package (scripts/install-deps.sh); nothing is
# vendored or downloaded at build time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SuiteSparse REQUIRED)          # cmake/FindSuiteSparse.cmake
find_package(CGAL REQUIRED)
find_package(Ceres REQUIRED)
# BLAS: OpenBLAS, serial (libopenblas-serial-dev). The 3-D insert's sparse LU
# (UMFPACK) spends most of its time in dense dgemm; OpenBLAS's kernels take a
# third off the 3-D curve's wall time against Debian's generic ATLAS
# (docs/rubber-model.md). Serial: the stage runs its models on its own threads
# (--jobs), a threaded BLAS would oversubscribe the cores. Debian's Ceres
# config names ATLAS's libraries by path (libceres.a was built beside ATLAS),
# and a library linked first supplies dgemm_ to all: they are replaced.
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
get_target_property(_ceres_links Ceres::ceres INTERFACE_LINK_LIBRARIES)
list(FILTER _ceres_links EXCLUDE REGEX "lib(f77blas|atlas)\\.so$")
list(APPEND _ceres_links ${BLAS_LIBRARIES})
set_target_properties(Ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES "${_ceres_links}")
# UMFPACK and CHOLMOD reach BLAS through libblas.so.3, whichever the machine's
# alternative is; the fe layer calls OpenBLAS itself (DenseKernelLibrary), so
# every program that links it loads OpenBLAS first, before libblas.so.3.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost 1.74 REQUIRED)           # header-only: Boost.Odeint
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)                 # zlib1g-dev: compressed .vtu arrays, timeseries.csv.gz
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)  # libmatio-dev (MAT v7.3 via HDF5): timeseries.mat

configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/simchair/version.h @ONLY)

# Layers, lowest first; a layer links only the ones before it:
#   core -> meshes -> fe -> characteristics -> dynamics -> stages -> pipeline -> python
add_subdirectory(core)
add_subdirectory(meshes)
add_subdirectory(fe)
add_subdirectory(characteristics)
add_subdirectory(dynamics)
add_subdirectory(stages)
add_subdirectory(pipeline)
# The Python front end (python/, issue 31), the last product layer. Not with
# SIMCHAIR_SANITIZE: a module built with ASan + UBSan cannot be loaded into
# Debian's python3, which is not (the sanitizer runtime must come first in
# the process), so the sanitizer build of CI has neither the module nor its
# tests. SIMCHAIR_PYTHON=OFF leaves it out of any build.
option(SIMCHAIR_PYTHON "Build the Python module (pybind11, Debian's python3)" ON)
if(SIMCHAIR_PYTHON AND NOT SIMCHAIR_SANITIZE AND NOT SIMCHAIR_FUZZ)
  add_subdirectory(python)
endif()

# Not BUILD_TESTING: CGAL's CMake config declares that option OFF.
option(SIMCHAIR_BUILD_TESTS "Build the test suite" ON)
option(SIMCHAIR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The peers (peers/): outside programs that check ours -- Simbody for the
# dynamics, the CalculiX (ccx) decks for the FE -- for the tests and benches
# only; no product library links them.
if(SIMCHAIR_BUILD_TESTS OR SIMCHAIR_BUILD_BENCHMARKS)
  find_package(Simbody 3.7 REQUIRED CONFIG)  # libsimbody-dev
  add_subdirectory(peers)
endif()
if(SIMCHAIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIMCHAIR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SIMCHAIR_FUZZ)
  add_subdirectory(fuzz)
endif()
