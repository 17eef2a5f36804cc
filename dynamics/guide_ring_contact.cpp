#include "dynamics/guide_ring_contact.h"

#include <cmath>

#include "core/ring_placement.h"
#include "dynamics/wheel_radial_position.h"

namespace simchair {

GuideRingCushion GuideRingCushionFrom(const PassageParameters::GuideRing& ring, double tube_outer_radius_m,
                                      const BullWheelParameters& wheel, double speed_m_per_s) {
  GuideRingCushion c;
  c.tube_rz = {ring.steel_radius_m, ring.steel_height_m};  // core/ring_placement.h TubeCentre_rz
  c.reach_m = CushionReach_m(tube_outer_radius_m, ring.cushion_thickness_m, ring.arm_radius_m);
  c.lead_in = {ring.lead_in_angle_rad, c.reach_m, wheel.rope_radius_m, wheel.straight_before_m, speed_m_per_s};
  return c;
}

GuideRingContact GuideRingCushionContact(const GuideRingCushion& cushion, const Eigen::Vector3d& p_AP_0,
                                         const AccompanyingFrameState& frame) {
  const WheelRadialPosition w = RadialPositionOf(p_AP_0, WheelAxisFromA_0(frame));
  Eigen::Vector2d tube_rz = cushion.tube_rz;
  if (cushion.lead_in.lead_in_rad > 0.0) tube_rz.x() -= RetractionAt(cushion.lead_in, frame.s_m).m;
  const CushionApproach a = CushionApproachAt(tube_rz, cushion.reach_m, w.rz);
  return {a.offset_m, a.depth_m, w.e_r_0};
}

double GuideRingDepthRate_m_per_s(const GuideRingCushion& cushion, const GuideRingContact& contact,
                                  const Eigen::Vector3d& v_P_0, const AccompanyingFrameState& frame) {
  const double o = contact.offset_m, root2 = cushion.reach_m * cushion.reach_m - o * o;
  if (!(root2 > 0.0)) return 0.0;
  const double o_dot = v_P_0.z(), r_dot = contact.e_r_0.dot(v_P_0);
  return -o * o_dot / std::sqrt(root2) - r_dot - RetractionAt(cushion.lead_in, frame.s_m).rate_m_per_s;
}

}  // namespace simchair
