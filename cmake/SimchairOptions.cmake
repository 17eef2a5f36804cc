# Warnings and sanitizers for every simchair target.
option(SIMCHAIR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIMCHAIR_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# Unity (jumbo) compilation of each layer library: its .cpp files compiled in
# batches of 8, so the Eigen, CGAL, Ceres and CLI11 headers are parsed and
# their templates instantiated once per batch instead of once per file. A
# clean build of the libraries takes 40 % less CPU (docs/performance.md);
# turn it off for quicker one-file rebuilds while editing. It requires that
# no two files of a layer define the same name in an anonymous namespace.
option(SIMCHAIR_UNITY_BUILD "Compile each layer library as a unity build" ON)
# The sanitizer build of CI compiles the NO_UNITY layers (fe/) in unity
# batches too: its run time matters little, and fe/ file by file is 14
# translation units each paying the sanitizers' instrumentation of the same
# inline Eigen code. The normal build keeps fe/ file by file (its rubber stage
# ran 40-55 % slower from unity batches, docs/performance.md).
option(SIMCHAIR_UNITY_ALL_LAYERS "Unity batches also for the NO_UNITY layers (for the sanitizer build)" OFF)
# One precompiled header for all layer libraries (Eigen/Core and the standard
# headers core/installation.h includes, which nearly every file includes):
# parsing them was most of the time of a small file of fe/, compiled file by
# file. It changes no generated code (the objects are identical, checked with
# objdump -d against a build without it); OFF for compilers without PCH.
option(SIMCHAIR_LAYER_PCH "Precompile the common headers of the layer libraries" ON)

add_library(simchair_warnings INTERFACE)
target_compile_options(simchair_warnings INTERFACE -Wall -Wextra)
# CI's Release build (.ci/run) turns every warning of our code into an error,
# so that a new warning fails CI instead of piling up (issue 25: four went
# unnoticed). Off by default: a newer compiler's new warning must not stop a
# user's build.
option(SIMCHAIR_WERROR "Treat warnings in simchair's own code as errors (CI)" OFF)
if(SIMCHAIR_WERROR)
  target_compile_options(simchair_warnings INTERFACE -Werror)
endif()

if(SIMCHAIR_FUZZ)
  # Coverage instrumentation for the libraries the fuzzers drive.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Eigen allocates through its own offset ("handmade") aligned malloc when it
  # sees __SANITIZE_ADDRESS__, plain malloc otherwise. Debian's libceres.a is
  # compiled without the sanitizer, and the linker keeps one copy of each
  # inline Eigen template: a matrix allocated by our copy and freed by Ceres's
  # (Covariance::GetCovarianceMatrix in LinerMomentFit) is a bad free. glibc's
  # and ASan's malloc are 16-byte aligned, Eigen's default alignment without
  # AVX, so both sides can use plain malloc.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(SIMCHAIR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen allocates through its own offset ("handmade") aligned malloc when it
  # sees __SANITIZE_ADDRESS__, plain malloc otherwise. Debian's libceres.a is
  # compiled without the sanitizer, and the linker keeps one copy of each
  # inline Eigen template: a matrix allocated by our copy and freed by Ceres's
  # (Covariance::GetCovarianceMatrix in LinerMomentFit) is a bad free. glibc's
  # and ASan's malloc are 16-byte aligned, Eigen's default alignment without
  # AVX, so both sides can use plain malloc.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12-14 with -fsanitize=address at -O1 warn "may be used uninitialized"
    # inside libstdc++'s <regex> for any std::regex (GCC bug 105616; GoogleMock
    # and three of our files use it). The normal build, without the
    # sanitizers, keeps the warning and is the build that has to be clean.
    target_compile_options(simchair_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

# The precompiled header every layer library reuses (REUSE_FROM needs a target
# that owns it; this one compiles one empty file). It has no compile
# definitions of its own, so any target with the same flags may use it: GCC
# accepts a PCH when the macros defined at its creation are defined alike in
# the user, and -Winvalid-pch (CMake adds it) would say if one were refused.
if(SIMCHAIR_LAYER_PCH)
  add_library(simchair_layer_pch OBJECT ${CMAKE_CURRENT_LIST_DIR}/pch_stub.cpp)
  set_target_properties(simchair_layer_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)  # as the layers that reuse it
  target_link_libraries(simchair_layer_pch PRIVATE Eigen3::Eigen simchair_warnings)
  target_precompile_headers(simchair_layer_pch PRIVATE <Eigen/Core> <filesystem> <map> <optional> <string>
                            <utility> <vector>)
endif()

# simchair_layer(NAME <layer> [NO_UNITY] [NO_PCH] DEPENDS <public deps...> PRIVATE <private deps...>)
# One static library per top-level folder, its sources globbed so that adding a
# file needs no CMake edit. NO_UNITY: compiled file by file even with
# SIMCHAIR_UNITY_BUILD (a layer whose hot loops GCC optimises worse inside a
# large unity translation unit). NO_PCH: without the shared precompiled header,
# for a layer whose compile options differ from it (meshes/: CGAL adds
# -frounding-math, and the PCH's inline functions would carry the options it
# was made with, not the layer's).
function(simchair_layer)
  cmake_parse_arguments(L "NO_UNITY;NO_PCH" "NAME" "DEPENDS;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)  # a layer still being written: headers only
    add_library(simchair_${L_NAME} INTERFACE)
    target_include_directories(simchair_${L_NAME} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
    target_link_libraries(simchair_${L_NAME} INTERFACE ${L_DEPENDS} ${L_PRIVATE})
    return()
  endif()
  add_library(simchair_${L_NAME} STATIC ${sources})
  # Position independent, so that a shared module (the Python front end of
  # issue 31) can link the static layers. Per library, not the global
  # CMAKE_POSITION_INDEPENDENT_CODE: that would also make the executables
  # -fPIE and the tests' shared precompiled header (an OBJECT library, -fPIC)
  # unusable for them.
  set_target_properties(simchair_${L_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(SIMCHAIR_UNITY_BUILD AND (NOT L_NO_UNITY OR SIMCHAIR_UNITY_ALL_LAYERS))
    set_target_properties(simchair_${L_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  if(SIMCHAIR_LAYER_PCH AND NOT L_NO_PCH)
    target_precompile_headers(simchair_${L_NAME} REUSE_FROM simchair_layer_pch)
  endif()
  target_include_directories(simchair_${L_NAME} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(simchair_${L_NAME} PUBLIC ${L_DEPENDS} PRIVATE simchair_warnings ${L_PRIVATE})
endfunction()
