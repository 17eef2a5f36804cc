// The guide ring's cushion against the hanger arm (paper Figs. 10-14), the
// ring fixed to the wheel: a circle about the wheel axis (core/ring_placement.h:
// the tube's centre line at radius steel.radius and height steel.height, the
// unloaded cushion's section a circle; reach = cushion outer radius + arm
// radius).
//
// The arm's contact point P is where it really is (p_AP_0 from phi, beta,
// chi; A with its lift; the wheel axis at p_AO_0): with (r, z) of P and e_r_0
// the horizontal unit vector from the axis through P,
//   offset o = z - steel.height                          (the cushion table's offset),
//   depth  d = sqrt(reach^2 - o^2) - (r - steel.radius)  (> 0 in contact; horizontal,
//                                                         towards the axis, as the table's).
// Off the plane y0 = 0 (beta, chi) P's radius grows as on any circle, r =
// sqrt((R_A + x)^2 + y^2): the plane of the old model missed that (about 7 mm
// at chi = 15 deg). The cushion's force on the arm, from the effective table
// over (offset, depth) (cushion_force_table.h), is F = F_h e_r_0 + F_v z0 at P.
#pragma once

#include <Eigen/Core>

#include "core/installation_parameters.h"
#include "dynamics/bull_wheel_path.h"
#include "dynamics/passage_parameters.h"
#include "dynamics/ring_lead_in.h"

namespace simchair {

struct GuideRingCushion {
  Eigen::Vector2d tube_rz = Eigen::Vector2d::Zero();  // the tube's centre line (r, z), full position
  double reach_m = 0.0;                               // cushion outer radius + arm radius
  // Lead-in (ring_lead_in.h): the centre line's radius retracted towards the
  // axis by the reach at the entry instant, easing out to tube_rz.
  RingLeadIn lead_in = {};
};

// tube_outer_radius_m from guide_ring.steel.ring_section (fe TubeOuterRadius_m).
GuideRingCushion GuideRingCushionFrom(const PassageParameters::GuideRing& ring, double tube_outer_radius_m,
                                      const BullWheelParameters& wheel, double speed_m_per_s);

struct GuideRingContact {
  double offset_m = 0.0;
  double depth_m = 0.0;                             // signed: negative clear of the cushion
  Eigen::Vector3d e_r_0 = Eigen::Vector3d::UnitX();  // outward horizontal at P, K0 axes (F_h's direction)
};

GuideRingContact GuideRingCushionContact(const GuideRingCushion& cushion, const Eigen::Vector3d& p_AP_0,
                                         const AccompanyingFrameState& frame);

// d' = -o o' / sqrt(reach^2 - o^2) - r' - retraction', o' = z'_P, r' = e_r . v_P
// (v_P the arm point's inertial velocity, K0 axes; the cushion is a torus
// about the wheel axis). 0 where the arm passes over or under the tube.
double GuideRingDepthRate_m_per_s(const GuideRingCushion& cushion, const GuideRingContact& contact,
                                  const Eigen::Vector3d& v_P_0, const AccompanyingFrameState& frame);

}  // namespace simchair
