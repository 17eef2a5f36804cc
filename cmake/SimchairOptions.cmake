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

add_library(simchair_warnings INTERFACE)
target_compile_options(simchair_warnings INTERFACE -Wall -Wextra)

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

# simchair_layer(NAME <layer> [NO_UNITY] DEPENDS <public deps...> PRIVATE <private deps...>)
# One static library per top-level folder, its sources globbed so that adding a
# file needs no CMake edit. NO_UNITY: compiled file by file even with
# SIMCHAIR_UNITY_BUILD (a layer whose hot loops GCC optimises worse inside a
# large unity translation unit).
function(simchair_layer)
  cmake_parse_arguments(L "NO_UNITY" "NAME" "DEPENDS;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)  # a layer still being written: headers only
    add_library(simchair_${L_NAME} INTERFACE)
    target_include_directories(simchair_${L_NAME} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
    target_link_libraries(simchair_${L_NAME} INTERFACE ${L_DEPENDS} ${L_PRIVATE})
    return()
  endif()
  add_library(simchair_${L_NAME} STATIC ${sources})
  if(SIMCHAIR_UNITY_BUILD AND NOT L_NO_UNITY)
    set_target_properties(simchair_${L_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  target_include_directories(simchair_${L_NAME} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(simchair_${L_NAME} PUBLIC ${L_DEPENDS} PRIVATE simchair_warnings ${L_PRIVATE})
endfunction()
