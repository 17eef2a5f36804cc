simchair_layer(NAME characteristics DEPENDS simchair_fe Ceres::ceres
  PRIVATE tomlplusplus::tomlplusplus)
