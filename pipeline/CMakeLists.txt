simchair_layer(NAME pipeline DEPENDS simchair_stages
  PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
add_executable(simchair main/simchair_main.cpp)
target_link_libraries(simchair PRIVATE simchair_pipeline CLI11::CLI11 simchair_warnings)
set_target_properties(simchair PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
