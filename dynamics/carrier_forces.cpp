#include "dynamics/carrier_forces.h"

#include <cmath>

#include "core/error.h"
#include "core/ring_placement.h"
#include "dynamics/contact_elements.h"

namespace simchair {

AppliedLoads EvaluateAppliedLoads(const CarrierForceModel& model, const AccompanyingFrameState& frame,
                                  const ContactState& contact, const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                                  const CarrierKinematics& kinematics) {
  const ContactElements elements(model);
  return EvaluateAppliedLoads(model, elements, frame, contact, q, q_dot, kinematics);
}

AppliedLoads EvaluateAppliedLoads(const CarrierForceModel& model, const ContactElements& elements,
                                  const AccompanyingFrameState& frame, const ContactState& contact,
                                  const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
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
    // The contact elements on body 2 (phase 2 only), in their order.
    for (int i = 0; i < elements.size(); ++i)
      if (elements[i].active()) elements[i].AddLoads(frame, contact[i], kinematics, &loads);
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

CarrierGeometry CarrierGeometryFrom(const GripParameters& grip, double hold_down_lever_m,
                                    double guide_ring_contact_height_m, const Eigen::Vector3d& p_CG2_2) {
  CarrierGeometry g;
  g.p_AG1_1 = grip.p_AG1_1;
  g.p_AC_1 = grip.p_AC_1;
  g.p_AS_1 = grip.p_AS_1;
  g.p_CG2_2 = p_CG2_2;
  g.p_CH_2 = HangerHeadPoint_1(grip, hold_down_lever_m) - g.p_AC_1;
  g.p_CP_2 = HangerArmPoint_1(grip, guide_ring_contact_height_m) - g.p_AC_1;
  return g;
}

}  // namespace simchair
