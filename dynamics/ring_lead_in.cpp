#include "dynamics/ring_lead_in.h"

#include <algorithm>

#include "dynamics/bull_wheel_path.h"

namespace simchair {

LeadInRetraction RetractionAt(const RingLeadIn& lead_in, double s_m) {
  if (!(lead_in.lead_in_rad > 0.0) || !(lead_in.rope_radius_m > 0.0)) return {};
  const double theta = (s_m - lead_in.entry_s_m) / lead_in.rope_radius_m;
  const double u = theta / lead_in.lead_in_rad;
  if (u >= 1.0) return {};
  const RampValue h = QuinticSmoothstep(std::clamp(u, 0.0, 1.0));
  const double du_dt = u > 0.0 ? lead_in.speed_m_per_s / (lead_in.rope_radius_m * lead_in.lead_in_rad) : 0.0;
  return {lead_in.clearance_m * std::max(0.0, 1.0 - h.h), -lead_in.clearance_m * h.dh_du * du_dt};
}

}  // namespace simchair
