// SI unit conversions shared by every layer: the installation file and the
// tables speak degrees and millimetres where engineers do; the code is SI.
#pragma once

#include <numbers>

namespace simchair {

inline constexpr double kDegree = std::numbers::pi / 180.0;  // rad per degree

}  // namespace simchair
