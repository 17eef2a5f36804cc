simchair_layer(NAME dynamics DEPENDS simchair_characteristics Boost::headers PRIVATE nlohmann_json::nlohmann_json)
