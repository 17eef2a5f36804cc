#include "dynamics/ring_contact_damping.h"

#include <algorithm>
#include <numbers>

namespace simchair {

double HuntCrossleyDamping_s_per_m(double loss_factor) {
  return 3.0 * std::numbers::pi * loss_factor / (4.0 * kLossFactorReferenceDepthRate_m_per_s);
}

double HuntCrossleyForce_N(double elastic_force_N, double damping_s_per_m, double depth_rate_m_per_s) {
  if (damping_s_per_m == 0.0) return elastic_force_N;
  return elastic_force_N * std::max(0.0, 1.0 + damping_s_per_m * depth_rate_m_per_s);
}

}  // namespace simchair
