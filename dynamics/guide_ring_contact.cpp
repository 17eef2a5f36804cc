#include "dynamics/guide_ring_contact.h"

#include "core/ring_placement.h"
#include "dynamics/wheel_radial_position.h"

namespace simchair {

GuideRingCushion GuideRingCushionFrom(const GuideRingParameters& ring, double tube_outer_radius_m) {
  GuideRingCushion c;
  c.tube_rz = TubeCentre_rz(ring);
  c.reach_m = CushionReach_m(ring, tube_outer_radius_m);
  return c;
}

GuideRingContact GuideRingCushionContact(const GuideRingCushion& cushion, const Eigen::Vector3d& p_AP_0,
                                         const AccompanyingFrameState& frame) {
  const WheelRadialPosition w = RadialPositionOf(p_AP_0, WheelAxisFromA_0(frame));
  const CushionApproach a = CushionApproachAt(cushion.tube_rz, cushion.reach_m, w.rz);
  return {a.offset_m, a.depth_m, w.e_r_0};
}

}  // namespace simchair
