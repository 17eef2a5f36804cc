// Equations of motion of the carrier by Newton-Euler with global Jacobians
// (paper Eqs. 3-4 and the Jacobian form behind Eqs. 5-7):
//
//   M(q) q'' + k(q, q', t) = q_e(q, q', t),
//   M   = sum_i  m_i J_Ti^T J_Ti + J_Ri^T I_i J_Ri,
//   k   = sum_i  J_Ti^T m_i a*_i + J_Ri^T (I_i alpha*_i + w_i x I_i w_i),
//   q_e = sum_i  J_Ti^T F_i + J_Ri^T M_i   (applied forces only, no joint forces),
//
// with the Jacobians and local accelerations of carrier_kinematics.h (body 1 =
// grip about its centre of mass G1, body 2 = hanger arm + chair + payload about
// G2), everything in K0 axes, the inertia tensors turned into K0 by
// R I R^T. Coordinates and frames: docs/conventions.md.
#pragma once

#include <Eigen/Core>

#include "core/installation_parameters.h"
#include "dynamics/bull_wheel_path.h"
#include "dynamics/carrier_forces.h"
#include "dynamics/carrier_kinematics.h"

namespace simchair {

struct CarrierMassModel {
  double grip_mass_kg = 0.0;
  Eigen::Matrix3d I_G1_1 = Eigen::Matrix3d::Zero();  // about G1, body-1 axes
  double body2_mass_kg = 0.0;
  Eigen::Matrix3d I_G2_2 = Eigen::Matrix3d::Zero();  // about G2, body-2 axes
};

// Everything that defines one carrier: geometry, masses, forces.
struct CarrierModel {
  CarrierGeometry geometry;
  CarrierMassModel mass;
  CarrierForceModel forces;
};

struct EquationsOfMotion {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d k = Eigen::Vector3d::Zero();
  Eigen::Vector3d q_e = Eigen::Vector3d::Zero();
  // The bodies' inertia tensors about their centres of mass in K0 axes
  // (R I R^T), kept for the joint forces (Eqs. 5-7).
  Eigen::Matrix3d I_G1_0 = Eigen::Matrix3d::Zero(), I_G2_0 = Eigen::Matrix3d::Zero();
};

EquationsOfMotion AssembleEquationsOfMotion(const CarrierMassModel& mass, const CarrierKinematics& kinematics,
                                            const Eigen::Vector3d& q_e);

// One full evaluation at (t, q, q'): kinematics, loads, equations, q''.
struct CarrierEvaluation {
  CarrierKinematics kinematics;
  AppliedLoads loads;
  EquationsOfMotion equations;
  Eigen::Vector3d q_ddot = Eigen::Vector3d::Zero();
};

// `elements`: the model's contact elements (contact_elements.h; made from
// model.forces when not given).
CarrierEvaluation EvaluateCarrier(const CarrierModel& model, const ContactElements& elements,
                                  const AccompanyingFrameState& frame, const ContactState& contact,
                                  const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot);
CarrierEvaluation EvaluateCarrier(const CarrierModel& model, const AccompanyingFrameState& frame,
                                  const ContactState& contact, const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot);

// Kinetic energy relative to the frame translating with A's velocity v_A_0
// (on a straight an inertial frame: the rope drives A and does work in the
// ground frame as soon as the chair's centre of mass moves along the rope)
// + gravity potential (height from A): conserved on a straight with every
// damper off (add k beta^2 / 2 for the rope torsion spring).
double MechanicalEnergy_J(const CarrierModel& model, const CarrierKinematics& kinematics,
                          const Eigen::Vector3d& v_A_0);

// Generalized momenta p = dT/dq' = sum m J_T^T v_G + J_R^T I w, T the kinetic
// energy in the ground frame (v_G, w inertial: the kinematics' v_0, w_0).
// Affine in q' with slope M(q): the sudden switch keeps p continuous.
Eigen::Vector3d GeneralizedMomenta(const CarrierMassModel& mass, const CarrierKinematics& kinematics);

// Inertia tensor of body i in K0 axes.
inline Eigen::Matrix3d InertiaInK0(const Eigen::Matrix3d& R_0_i, const Eigen::Matrix3d& I_i) {
  return R_0_i * I_i * R_0_i.transpose();
}

// chi at which body 2 hangs in equilibrium about the pin axis x1 for given phi,
// beta (gravity alone): the stable root of the moment about x1.
double StaticChi_rad(const CarrierGeometry& geometry, double phi_rad, double beta_rad);

}  // namespace simchair
