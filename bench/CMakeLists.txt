# Google Benchmark programs, one per file bench/*_bench.cpp. CI runs each once
# (scripts/run-benchmarks.sh --smoke); the numbers in docs/performance.md are
# from hand runs.
find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(bench_source ${benches})
  get_filename_component(name ${bench_source} NAME_WE)
  add_executable(${name} ${bench_source})
  target_link_libraries(${name} PRIVATE simchair_pipeline simchair_peers benchmark::benchmark simchair_warnings)
  target_compile_definitions(${name} PRIVATE SIMCHAIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
