#include "characteristics/hold_down_ring_moment.h"

#include <cmath>

#include "core/error.h"

namespace simchair {

HoldDownRingMoment HoldDownRingMomentFromInsert(const Eigen::VectorXd& depth_m, const Eigen::VectorXd& force_N,
                                                double lever_m, double contact_angle_rad, const std::string& name) {
  const Eigen::Index n = depth_m.size();
  if (n < 2 || force_N.size() != n) throw InputError(name + ": the insert curve needs at least two rows");
  if (!(lever_m > 0.0) || !std::isfinite(lever_m)) {
    throw InputError("lever = " + std::to_string(lever_m) + " m; expected a positive length");
  }
  if (!std::isfinite(contact_angle_rad)) throw InputError("the contact angle is not finite");
  double force_scale = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(depth_m(i)) || !std::isfinite(force_N(i))) {
      throw InputError(name + ": row " + std::to_string(i + 1) + " has a non-finite value");
    }
    if (depth_m(i) < 0.0 || (i > 0 && !(depth_m(i) > depth_m(i - 1)))) {
      throw InputError(name + ": row " + std::to_string(i + 1) + ": depth_m " + std::to_string(depth_m(i)) +
                       "; expected depths >= 0, strictly increasing");
    }
    if (force_N(i) < 0.0) {
      throw InputError(name + ": row " + std::to_string(i + 1) + ": force_N " + std::to_string(force_N(i)) +
                       " is negative; the insert can only push");
    }
    force_scale = std::max(force_scale, force_N(i));
  }
  if (depth_m(0) == 0.0 && force_N(0) > 1e-9 * force_scale + 1e-12) {
    throw InputError(name + ": force_N at depth 0 is " + std::to_string(force_N(0)) +
                     "; expected 0 at first contact");
  }
  const Eigen::Index offset = depth_m(0) > 0.0 ? 1 : 0;
  const Eigen::Index rows = n + offset;
  HoldDownRingMoment m;
  m.phi_rad.resize(rows);
  m.M_Nm.resize(rows);
  m.depth_m.resize(rows);
  m.force_N.resize(rows);
  // Row j of the output is depth row (rows - 1 - j): deepest first.
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double d = k < offset ? 0.0 : depth_m(k - offset);
    const double F = k < offset ? 0.0 : (depth_m(k - offset) == 0.0 ? 0.0 : force_N(k - offset));
    const Eigen::Index j = rows - 1 - k;
    m.depth_m(j) = d;
    m.force_N(j) = F;
    m.phi_rad(j) = contact_angle_rad - d / lever_m;
    m.M_Nm(j) = lever_m * F;
  }
  return m;
}

}  // namespace simchair
