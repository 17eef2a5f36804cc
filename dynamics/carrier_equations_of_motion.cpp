#include "dynamics/carrier_equations_of_motion.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/error.h"
#include "dynamics/contact_elements.h"

namespace simchair {

EquationsOfMotion AssembleEquationsOfMotion(const CarrierMassModel& mass, const CarrierKinematics& k,
                                            const Eigen::Vector3d& q_e) {
  EquationsOfMotion eom;
  eom.q_e = q_e;
  auto add_body = [&eom](double m, const Eigen::Matrix3d& I_body, const BodyKinematics& body,
                         const PointKinematics& G, Eigen::Matrix3d* I_0_out) {
    const Eigen::Matrix3d& I_0 = *I_0_out = InertiaInK0(body.R_0_i, I_body);
    eom.M.noalias() += m * G.J_0.transpose() * G.J_0 + body.J_0.transpose() * I_0 * body.J_0;
    eom.k.noalias() += m * G.J_0.transpose() * G.a_star_0 +
                       body.J_0.transpose() * (I_0 * body.alpha_star_0 + body.w_0.cross(I_0 * body.w_0));
  };
  add_body(mass.grip_mass_kg, mass.I_G1_1, k.body1, k.G1, &eom.I_G1_0);
  add_body(mass.body2_mass_kg, mass.I_G2_2, k.body2, k.G2, &eom.I_G2_0);
  return eom;
}

CarrierEvaluation EvaluateCarrier(const CarrierModel& model, const AccompanyingFrameState& frame,
                                  const ContactState& contact, const Eigen::Vector3d& q,
                                  const Eigen::Vector3d& q_dot) {
  const ContactElements elements(model.forces);
  return EvaluateCarrier(model, elements, frame, contact, q, q_dot);
}

CarrierEvaluation EvaluateCarrier(const CarrierModel& model, const ContactElements& elements,
                                  const AccompanyingFrameState& frame, const ContactState& contact,
                                  const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot) {
  CarrierEvaluation e;
  // A contact point needs its Jacobian only where an element pushes on it.
  ContactPointMotion points = ContactPointMotion::PositionsOnly();
  if (frame.phase == PassagePhase::kBullWheel)
    for (int i = 0; i < elements.size(); ++i)
      if (contact[i] && elements[i].active()) points.At(elements[i].point()) = true;
  e.kinematics = EvaluateCarrierKinematics(model.geometry, q, q_dot, frame, points);
  e.loads = EvaluateAppliedLoads(model.forces, elements, frame, contact, q, q_dot, e.kinematics);
  e.equations = AssembleEquationsOfMotion(model.mass, e.kinematics, GeneralizedAppliedForces(e.loads, e.kinematics));
  // M is symmetric positive definite for a positive-definite body inertia.
  const Eigen::LLT<Eigen::Matrix3d> llt(e.equations.M);
  if (llt.info() != Eigen::Success) {
    throw SolverError("the mass matrix M(q) is not positive definite at phi = " + std::to_string(q(0)) +
                      " rad (check the bodies' inertia tensors)");
  }
  e.q_ddot = llt.solve(e.equations.q_e - e.equations.k);
  return e;
}

double MechanicalEnergy_J(const CarrierModel& model, const CarrierKinematics& k, const Eigen::Vector3d& v_A_0) {
  const CarrierMassModel& m = model.mass;
  const double g = model.forces.gravity_m_per_s2;
  // w . (R I R^T) w = (R^T w) . I (R^T w): in body axes, no R I R^T needed.
  const Eigen::Vector3d w1_1 = k.body1.R_0_i.transpose() * k.body1.w_0;
  const Eigen::Vector3d w2_2 = k.body2.R_0_i.transpose() * k.body2.w_0;
  const double kinetic = 0.5 * m.grip_mass_kg * (k.G1.v_0 - v_A_0).squaredNorm() +
                         0.5 * m.body2_mass_kg * (k.G2.v_0 - v_A_0).squaredNorm() +
                         0.5 * w1_1.dot(m.I_G1_1 * w1_1) + 0.5 * w2_2.dot(m.I_G2_2 * w2_2);
  const double potential = g * (m.grip_mass_kg * k.G1.p_0.z() + m.body2_mass_kg * k.G2.p_0.z());
  return kinetic + potential;
}

Eigen::Vector3d GeneralizedMomenta(const CarrierMassModel& mass, const CarrierKinematics& k) {
  const Eigen::Matrix3d I1_0 = InertiaInK0(k.body1.R_0_i, mass.I_G1_1);
  const Eigen::Matrix3d I2_0 = InertiaInK0(k.body2.R_0_i, mass.I_G2_2);
  return mass.grip_mass_kg * k.G1.J_0.transpose() * k.G1.v_0 + k.body1.J_0.transpose() * (I1_0 * k.body1.w_0) +
         mass.body2_mass_kg * k.G2.J_0.transpose() * k.G2.v_0 + k.body2.J_0.transpose() * (I2_0 * k.body2.w_0);
}

double StaticChi_rad(const CarrierGeometry& geometry, double phi_rad, double beta_rad) {
  // Body 2's potential about the pin: V(chi) ~ g1 . Rx(chi) p with p = p_CG2_2
  // and g1 = R_0_1^T z0 = c B + s A; its minimum is at chi = atan2(-A, -B).
  const CarrierConfiguration<double> c = CarrierConfigurationAt(geometry, Eigen::Vector3d(phi_rad, beta_rad, 0.0));
  const Eigen::Vector3d g1 = c.R_0_1.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& p = geometry.p_CG2_2;
  const double A = g1.z() * p.y() - g1.y() * p.z();
  const double B = g1.y() * p.y() + g1.z() * p.z();
  if (A == 0.0 && B == 0.0) return 0.0;  // centre of mass on the pin axis: any chi
  return std::atan2(-A, -B);
}

}  // namespace simchair
