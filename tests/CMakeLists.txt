# GoogleTest programs in tests/<layer>/, linked to that layer's library (the
# layout below). Labels: the layer's name; files named *_regression_test
# or *_peer_test (CalculiX and Simbody comparisons) are also labelled "slow"
# (peer tests "peer" too), so `ctest -LE slow` is the quick subset; files named
# *_slurm_test submit jobs to a Slurm cluster (labels "slurm" and "slow"; they
# skip, saying why, where sbatch is absent or no cluster answers).
find_package(GTest REQUIRED)
include(GoogleTest)
# OFF builds only the quick subset's programs: the sanitizer build of CI runs
# `-LE slow` alone, and the regression and peer programs are a third of its
# compile time.
option(SIMCHAIR_BUILD_SLOW_TESTS "Build the regression and peer test programs (labelled slow)" ON)
# Each layer's quick tests (every *_test.cpp not named *_regression_test,
# *_peer_test or *_slurm_test) are one program, <layer>_tests, compiled as a
# unity build (batches of 8 files, as the libraries; SIMCHAIR_UNITY_BUILD)
# with GoogleTest and Eigen precompiled (one PCH for all programs): CI builds everything twice on two
# cores, and one program per file spent most of that compiling the same
# headers and linking the same libraries 50 times. ctest still lists and runs
# every test case on its own (gtest_discover_tests), so a crash or a sanitizer
# abort stops one case, not the layer. The files of a layer therefore may not
# define the same name in their anonymous namespaces.
# Each slow program stays one file, one program and one ctest entry: its
# fixtures share one expensive run (SetUpTestSuite) instead of repeating it
# per case (and gtest_discover_tests' PROPERTIES would split the label list).
# Every test program's main (tests/support/test_main.cpp): the CLI's and the
# benchmarks' allocator settings (core/process_tuning.h), then GoogleTest.
add_library(simchair_test_main STATIC support/test_main.cpp)
target_link_libraries(simchair_test_main PUBLIC simchair_core GTest::gtest GTest::gmock PRIVATE simchair_warnings)

# Every test program, quick or slow, reuses one precompiled header
# (GoogleTest, GoogleMock, Eigen/Dense, <filesystem>, <string>, <vector>),
# owned by simchair_test_pch: one PCH per program cost 20-28 s of CPU each,
# twelve of them in the Release build and seven in the sanitizer build. Its
# owner has no compile definitions of its own (SIMCHAIR_SOURCE_DIR and
# SIMCHAIR_BINARY would invalidate it wherever they differed), so the layer
# libraries' interface definitions (Ceres', Boost's) on the test programs are
# only additions, which GCC accepts; -Winvalid-pch would say otherwise.
add_library(simchair_test_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_stub.cpp)
target_link_libraries(simchair_test_pch PRIVATE GTest::gtest GTest::gmock Eigen3::Eigen simchair_warnings)
target_precompile_headers(simchair_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense> <filesystem>
                          <string> <vector>)

function(simchair_test_program target layer)
  target_precompile_headers(${target} REUSE_FROM simchair_test_pch)
  target_link_libraries(${target} PRIVATE simchair_${layer} simchair_test_main GTest::gmock simchair_warnings)
  target_compile_definitions(${target} PRIVATE
    SIMCHAIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SIMCHAIR_BINARY="$<TARGET_FILE:simchair>")
  if(layer MATCHES "^(fe|dynamics|peers)$")
    # Their regression and peer tests build the models of the reference
    # installation through the stages' installation-to-model step
    # (stages/rubber_stage.h HoldDownInsertSetup, stages/simulate_stage.h
    # ReadPassageTables) and read the tables the stages wrote.
    target_link_libraries(${target} PRIVATE simchair_stages)
  endif()
  if(layer STREQUAL "core")
    target_link_libraries(${target} PRIVATE ZLIB::ZLIB)  # vtk_writer_test decodes the compressed arrays
  endif()
  if(layer STREQUAL "pipeline")
    add_dependencies(${target} simchair)  # the pipeline tests run the executable
    target_link_libraries(${target} PRIVATE tomlplusplus::tomlplusplus)  # stage_key_map_test edits the TOML
  endif()
endfunction()

foreach(layer core meshes fe characteristics dynamics stages pipeline peers)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  set(quick_sources "")
  foreach(test_source ${tests})
    get_filename_component(name ${test_source} NAME_WE)
    if(NOT name MATCHES "_(regression|peer|slurm)_test$")
      list(APPEND quick_sources ${test_source})
      continue()
    endif()
    if(NOT SIMCHAIR_BUILD_SLOW_TESTS)
      continue()
    endif()
    set(target ${layer}_${name})
    add_executable(${target} ${test_source})
    simchair_test_program(${target} ${layer})
    set(labels ${layer} slow)
    if(name MATCHES "_peer_test$")
      list(APPEND labels peer)
    endif()
    if(name MATCHES "_slurm_test$")
      list(APPEND labels slurm)
    endif()
    add_test(NAME ${target} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # COST: on a fresh machine (no ctest cost data yet) the long programs
    # start first, so that `ctest -j2` fills the other core with the quick
    # tests instead of ending on one long CalculiX run.
    set(cost 100)
    if(name MATCHES "rubber_cushion_calculix")
      set(cost 2000)  # the longest of all: about 1 min of one core
    elseif(name MATCHES "calculix|segment_mesh_convergence")
      set(cost 1000)
    endif()
    set_tests_properties(${target} PROPERTIES LABELS "${labels}" TIMEOUT 1200 COST ${cost})
    if(name MATCHES "_slurm_test$")
      # No cluster here: the program says so on one line and ctest shows it skipped.
      set_tests_properties(${target} PROPERTIES SKIP_REGULAR_EXPRESSION "\\[slurm\\] skipped: ")
    endif()
  endforeach()
  if(quick_sources)
    set(target ${layer}_tests)
    add_executable(${target} ${quick_sources})
    simchair_test_program(${target} ${layer})
    set_target_properties(${target} PROPERTIES UNITY_BUILD ${SIMCHAIR_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      PROPERTIES LABELS "${layer}" TIMEOUT 900)
  endif()
endforeach()

# The Python front end's pytest files (tests/python/test_*.py; python/, issue
# 31), one ctest entry per file, label `python`: the package from
# build/python, Debian's python3. Absent where the module is not built (the
# sanitizer build: python/CMakeLists.txt). test_threads times two threads
# against one: RUN_SERIAL, so that CI's -j2 runs nothing beside it.
if(TARGET _simchair)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${SIMCHAIR_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${SIMCHAIR_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;SIMCHAIR_SOURCE_DIR=${PROJECT_SOURCE_DIR};SIMCHAIR_BINARY=$<TARGET_FILE:simchair>")
    if(name STREQUAL "test_threads")
      set_tests_properties(python_${name} PROPERTIES RUN_SERIAL TRUE)
    endif()
  endforeach()
endif()
