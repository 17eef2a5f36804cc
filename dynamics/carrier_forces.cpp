#include "dynamics/carrier_forces.h"

#include <cmath>

#include "core/error.h"
#include "core/ring_placement.h"
#include "dynamics/ring_contact_damping.h"

namespace simchair {

double HoldDownDepth_m(const CarrierForceModel& model, const AccompanyingFrameState& frame,
                       const Eigen::Vector3d& p_AH_0) {
  return HoldDownInsertContact(model.hold_down_insert, p_AH_0, frame).depth_m;
}

double GuideRingDepth_m(const CarrierForceModel& model, const AccompanyingFrameState& frame,
                        const Eigen::Vector3d& p_AP_0) {
  return GuideRingCushionContact(model.guide_ring_cushion, p_AP_0, frame).depth_m;
}

namespace {

// The rings on body 2 (phase 2 only). In contact the force laws are the
// tables' (their analytic continuation inside a step whose contact is frozen;
// the integrator ends every step at the located depth zero).
void AddRingLoads(const CarrierForceModel& model, const AccompanyingFrameState& frame, const ContactState& contact,
                  const CarrierKinematics& kinematics, AppliedLoads* loads) {
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitY(), z0 = Eigen::Vector3d::UnitZ();
  if (model.hold_down) {
    const HoldDownContact c = HoldDownInsertContact(model.hold_down_insert, kinematics.H.p_0, frame);
    loads->hold_down_depth_m = c.depth_m;
    if (contact.hold_down) {
      loads->hold_down_force_N = model.hold_down->Value(c.depth_m);
      if (model.hold_down_damping_s_per_m != 0.0) {
        const double rate = HoldDownDepthRate_m_per_s(model.hold_down_insert, c, kinematics.H.v_0, frame);
        loads->hold_down_force_N = HuntCrossleyForce_N(loads->hold_down_force_N, model.hold_down_damping_s_per_m, rate);
      }
      loads->F_H_0 = loads->hold_down_force_N * c.normal_0;
      loads->hold_down_moment_Nm = kinematics.H.p_0.cross(loads->F_H_0).dot(y0);
    }
  }
  if (model.guide_ring) {
    const GuideRingContact c = GuideRingCushionContact(model.guide_ring_cushion, kinematics.P.p_0, frame);
    loads->guide_ring_depth_m = c.depth_m;
    loads->guide_ring_offset_m = c.offset_m;
    if (contact.guide_ring) {
      CushionForceTable::Force F = model.guide_ring->At(c.offset_m, c.depth_m);
      if (model.guide_ring_damping_s_per_m != 0.0) {
        // The factor of F_h scales F_v too: the cushion's force keeps its direction.
        const double rate = GuideRingDepthRate_m_per_s(model.guide_ring_cushion, c, kinematics.P.v_0, frame);
        const double factor = HuntCrossleyForce_N(1.0, model.guide_ring_damping_s_per_m, rate);
        F.F_h_N *= factor;
        F.F_v_N *= factor;
      }
      loads->guide_ring_F_h_N = F.F_h_N;
      loads->guide_ring_F_v_N = F.F_v_N;
      loads->F_P_0 = F.F_h_N * c.e_r_0 + F.F_v_N * z0;
    }
  }
}

}  // namespace

AppliedLoads EvaluateAppliedLoads(const CarrierForceModel& model, const AccompanyingFrameState& frame,
                                  const ContactState& contact, const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                                  const CarrierKinematics& kinematics) {
  AppliedLoads loads;
  const Eigen::Vector3d z0 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitY();
  loads.F_G1_0 = -model.grip_mass_kg * model.gravity_m_per_s2 * z0;
  loads.F_G2_0 = -model.body2_mass_kg * model.gravity_m_per_s2 * z0;
  const Eigen::Vector3d z1 = kinematics.body1.R_0_i.col(2);
  const CarrierRestraints& r = model.restraints;
  if (frame.phase == PassagePhase::kBullWheel) {
    loads.liner_moment_Nm = model.liner ? model.liner->Value(q(0)) : 0.0;
    loads.swing_damping_moment_Nm = -r.swing_damping_Nms_per_rad * q_dot(0);
    loads.torsion_moment_Nm = -r.torsion_stiffness_Nm_per_rad * q(1) - r.torsion_damping_Nms_per_rad * q_dot(1);
    AddRingLoads(model, frame, contact, kinematics, &loads);
  } else {
    loads.torsion_moment_Nm =
        -r.rope_torsion_stiffness_Nm_per_rad * q(1) - r.rope_torsion_damping_Nms_per_rad * q_dot(1);
  }
  loads.M_1_0 = (loads.liner_moment_Nm + loads.swing_damping_moment_Nm) * y0 + loads.torsion_moment_Nm * z1;
  return loads;
}

Eigen::Vector3d GeneralizedAppliedForces(const AppliedLoads& loads, const CarrierKinematics& k) {
  return k.G1.J_0.transpose() * loads.F_G1_0 + k.body1.J_0.transpose() * loads.M_1_0 +
         k.G2.J_0.transpose() * loads.F_G2_0 + k.H.J_0.transpose() * loads.F_H_0 +
         k.P.J_0.transpose() * loads.F_P_0;
}

CarrierGeometry CarrierGeometryFrom(const GripParameters& grip, const HoldDownRingParameters& hold_down_ring,
                                    const GuideRingParameters& guide_ring, const Eigen::Vector3d& p_CG2_2) {
  CarrierGeometry g;
  g.p_AG1_1 = grip.p_AG1_1;
  g.p_AC_1 = grip.p_AC_1;
  g.p_AS_1 = grip.p_AS_1;
  g.p_CG2_2 = p_CG2_2;
  g.p_CH_2 = HangerHeadPoint_1(grip, hold_down_ring) - g.p_AC_1;
  g.p_CP_2 = HangerArmPoint_1(grip, guide_ring) - g.p_AC_1;
  return g;
}

}  // namespace simchair
