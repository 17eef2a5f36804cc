// The unit a simchair column name carries in its suffix ("phi_rad" -> "rad",
// "MC_y_Nm" -> "N*m", "phi_dot_rad_s" -> "rad/s"), for formats that keep the
// unit beside the value (the MAT file's `units` struct). Names without a unit
// suffix (phase, contact flags, counts) are dimensionless: "1".
#pragma once

#include <string>

namespace simchair {

std::string UnitOfColumn(const std::string& column_name);

}  // namespace simchair
