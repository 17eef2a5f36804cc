# The outside peers of simchair's own models, linked by tests and benches
# only (the top CMakeLists adds this folder only with SIMCHAIR_BUILD_TESTS or
# SIMCHAIR_BUILD_BENCHMARKS): Simbody for the passage dynamics, and the
# CalculiX input decks and result readers (calculix_*: the guide ring's beam
# and solid models, the rubber sections) for the FE.
#
# Simbody itself is one C++17 translation unit (simbody/): Simbody 3.7's
# headers do not compile as C++20 (ambiguous reversed operator== on its index
# types). Its imported targets put the headers on the -isystem path, so their
# own warnings do not count against our build.
add_library(simchair_peers_simbody STATIC simbody/simbody_carrier_engine.cpp simbody/simbody_hunt_crossley_impact.cpp)
# Hidden visibility: the out-of-line copies of Simbody's inline functions that
# this translation unit emits must not be exported from the test programs,
# where they would stand in for the library's own (ELF interposition); one
# such copy, of the State's cache bookkeeping, did not match the library and
# crashed it.
set_target_properties(simchair_peers_simbody PROPERTIES CXX_STANDARD 17
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(simchair_peers_simbody PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simchair_peers_simbody PUBLIC Eigen3::Eigen PRIVATE SimTKsimbody simchair_warnings)

simchair_layer(NAME peers DEPENDS simchair_dynamics PRIVATE simchair_peers_simbody)
