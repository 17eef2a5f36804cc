#include "peers/calculix_dat_forces.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace simchair {

std::vector<CalculixTotalForce> ParseCalculixTotalForces(std::string_view dat_text, const std::string& set_name) {
  std::vector<CalculixTotalForce> forces;
  std::istringstream in{std::string(dat_text)};
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("total force") == std::string::npos || line.find(set_name) == std::string::npos) continue;
    const size_t at = line.find("time");
    if (at == std::string::npos) throw SolverError("ccx .dat: no time in \"" + line + "\"");
    const double t = std::strtod(line.c_str() + at + 4, nullptr);
    std::string values;
    while (std::getline(in, values) && values.find_first_not_of(" \t\r") == std::string::npos) {
    }
    std::istringstream v(values);
    double fx = NAN, fy = NAN, fz = NAN;
    v >> fx >> fy >> fz;
    if (!std::isfinite(fx) || !std::isfinite(fy) || !std::isfinite(fz) || !(t > 0.0))
      throw SolverError("ccx .dat: cannot read the " + set_name + " force \"" + values + "\" at time " +
                        std::to_string(t));
    forces.push_back({t, Eigen::Vector3d(fx, fy, fz)});
  }
  if (forces.empty()) throw SolverError("ccx .dat: no " + set_name + " force block");
  return forces;
}

}  // namespace simchair
