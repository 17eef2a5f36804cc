#include "core/column_unit.h"

#include <array>
#include <utility>

namespace simchair {

std::string UnitOfColumn(const std::string& name) {
  // Longest suffix first: "_rad_s2" before "_rad_s" before "_s".
  static const std::array<std::pair<const char*, const char*>, 17> suffixes = {{
      {"_rad_s2", "rad/s^2"}, {"_rad_s", "rad/s"},   {"_m_per_s", "m/s"}, {"_N_per_m", "N/m"},
      {"_Nm_per_rad", "N*m/rad"}, {"_rad", "rad"},   {"_deg", "deg"},     {"_Nm", "N*m"},
      {"_MPa", "MPa"},        {"_Pa", "Pa"},         {"_kg", "kg"},       {"_J", "J"},
      {"_N", "N"},            {"_mm", "mm"},         {"_m", "m"},         {"_s", "s"},
      {"_Hz", "Hz"},
  }};
  std::size_t best = 0;
  const char* unit = "1";
  for (const auto& [suffix, u] : suffixes) {
    const std::string s(suffix);
    if (name.size() > s.size() && s.size() > best && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      best = s.size();
      unit = u;
    }
  }
  return unit;
}

}  // namespace simchair
