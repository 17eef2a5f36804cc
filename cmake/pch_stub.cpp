// The one source of simchair_layer_pch and simchair_test_pch (cmake/
// SimchairOptions.cmake, tests/CMakeLists.txt): targets that exist to own the
// precompiled header the layer libraries, respectively the test programs, reuse.
