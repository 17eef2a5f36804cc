// Physics checks of the equations of motion (issue 6 "What it must show"):
// compound pendulum, energy conservation, the rotating-frame equilibrium, the
// chair at rest, M_Cx = 0, and the parts of M q'' + k = q_e against finite
// differences of the energies.
#include "dynamics/carrier_equations_of_motion.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "dynamics/joint_forces.h"
#include "dynamics/passage_integrator.h"
#include "dynamics_test_support.h"
#include "tests/support/finite_difference.h"

namespace simchair::carrier_equations_of_motion_test {
namespace {

using testing::AsymmetricModel;
using testing::CentralDifferenceGradient;
using testing::CentralDifferenceJacobian;
using testing::EmptyChairModel;
using testing::MatchesCentralDifferences;

// A straight of `duration` seconds only (phase 1), K0 translating at 2.6 m/s.
BullWheelPath StraightOnly(double duration_s) {
  BullWheelPathParameters p;
  p.speed_m_per_s = 2.6;
  p.rope_radius_m = 2.4;
  p.straight_before_m = 2.6 * duration_s;
  return BullWheelPath(p);
}

// The body's second moments about A (J = integral r r^T dm) at zero angles.
Eigen::Matrix3d SecondMomentsAboutA(const Eigen::Matrix3d& I_G, double m, const Eigen::Vector3d& r) {
  // I_G = tr(J_G) E - J_G  =>  J_G = tr(I_G)/2 E - I_G.
  const Eigen::Matrix3d J_G = 0.5 * I_G.trace() * Eigen::Matrix3d::Identity() - I_G;
  return J_G + m * r * r.transpose();
}

TEST(CompoundPendulum, SmallAmplitudePeriodMatchesClosedForm) {
  const CarrierModel model = EmptyChairModel();  // all restraints off: no tables, zero springs
  const CarrierGeometry& g = model.geometry;
  // Closed form, by hand: T = 2 pi sqrt(I_A,yy / (m g d)) for the rigid carrier (chi stays 0:
  // the bodies are symmetric about the x-z plane).
  const Eigen::Vector3d r1 = g.p_AG1_1, r2 = g.p_AC_1 + g.p_CG2_2;
  const double m1 = model.mass.grip_mass_kg, m2 = model.mass.body2_mass_kg, m = m1 + m2;
  const double I_A = model.mass.I_G1_1(1, 1) + m1 * (r1.x() * r1.x() + r1.z() * r1.z()) + model.mass.I_G2_2(1, 1) +
                     m2 * (r2.x() * r2.x() + r2.z() * r2.z());
  const Eigen::Vector3d r_G = (m1 * r1 + m2 * r2) / m;
  const double d = std::hypot(r_G.x(), r_G.z());
  const double period = 2.0 * M_PI * std::sqrt(I_A / (m * 9.81 * d));
  const double phi_static = std::atan2(r_G.x(), -r_G.z());  // centre of mass under A
  IntegratorSettings settings;
  settings.relative_tolerance = 1e-11;
  settings.absolute_tolerance = 1e-13;
  settings.output_interval_s = 1e-3;
  const double amplitude = 1e-3;
  const PassageResult r = IntegratePassage(model, StraightOnly(10.0), Eigen::Vector3d(phi_static + amplitude, 0, 0),
                                           Eigen::Vector3d::Zero(), settings);
  std::vector<double> crossings;  // upward zero crossings of phi - phi_static
  for (size_t i = 1; i < r.samples.size(); ++i) {
    const double a = r.samples[i - 1].q(0) - phi_static, b = r.samples[i].q(0) - phi_static;
    if (a < 0.0 && b >= 0.0)
      crossings.push_back(r.samples[i - 1].t_s + (r.samples[i].t_s - r.samples[i - 1].t_s) * (-a) / (b - a));
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 1e-3) << "measured " << measured << " s, closed form " << period << " s";
  for (const PassageSample& s : r.samples) {
    EXPECT_LT(std::abs(s.q(1)), 1e-12);
    EXPECT_LT(std::abs(s.q(2)), 1e-12);
  }
}

TEST(CompoundPendulum, EnergyIsConservedOverTenSecondsWithDampersOff) {
  // Every coupling (products of inertia, forward offsets), large motion; the
  // only restraint is the conservative rope torsion spring (without it beta
  // would drift towards 90 deg, where the coordinates are singular), whose
  // energy k beta^2 / 2 is added.
  CarrierModel model = AsymmetricModel();
  const double k_rope = 6e3;
  model.forces.restraints.rope_torsion_stiffness_Nm_per_rad = k_rope;
  IntegratorSettings settings;
  settings.relative_tolerance = 1e-12;
  settings.absolute_tolerance = 1e-14;
  settings.output_interval_s = 1e-2;
  const PassageResult r = IntegratePassage(model, StraightOnly(10.0), Eigen::Vector3d(0.4, 0.3, -0.35),
                                           Eigen::Vector3d(0.2, -0.5, 0.8), settings);
  auto energy = [&](const PassageSample& s) { return s.energy_J + 0.5 * k_rope * s.q(1) * s.q(1); };
  const double e0 = energy(r.samples.front());
  double worst = 0.0, beta_max = 0.0;
  for (const PassageSample& s : r.samples) {
    worst = std::max(worst, std::abs(energy(s) - e0));
    beta_max = std::max(beta_max, std::abs(s.q(1)));
  }
  EXPECT_LT(worst / std::abs(e0), 1e-8) << "E0 = " << e0 << " J, worst drift " << worst << " J";
  EXPECT_GT(beta_max, 0.25);  // the motion is not small
  EXPECT_GT(r.samples.back().t_s, 9.999);
}

TEST(RotatingFrame, DampedArcSettlesAtTheQuasiStaticPendulumAngle) {
  // Bodies whose second moments about A are isotropic in the x-z plane
  // (J_xx = J_zz, J_xz = 0): the centrifugal field then gives the moment
  // Omega^2 R m z_G about y0 and the equilibrium is tan(phi) = -Omega^2 R / g.
  CarrierModel model;
  model.mass.grip_mass_kg = 14.0;
  model.mass.I_G1_1 = Eigen::Vector3d(0.10, 0.15, 0.10).asDiagonal();  // I_xx = I_zz: J_xx = J_zz
  model.geometry.p_AG1_1 = Eigen::Vector3d::Zero();
  model.geometry.p_AC_1 = Eigen::Vector3d(0.0, 0.0, -0.2);
  model.geometry.p_CG2_2 = Eigen::Vector3d(0.0, 0.0, -1.8);
  const double m2 = 300.0, kx2 = 4.1, ky2 = 0.2, kz2 = 0.1;  // kx2 = rho^2 + kz2 with rho = 2 m
  model.mass.body2_mass_kg = m2;
  model.mass.I_G2_2 = Eigen::Vector3d(m2 * (ky2 + kz2), m2 * (kx2 + kz2), m2 * (kx2 + ky2)).asDiagonal();
  model.geometry.p_CH_2 = Eigen::Vector3d::Zero();
  model.geometry.p_CP_2 = Eigen::Vector3d(0, 0, -0.7);
  model.forces.grip_mass_kg = 14.0;
  model.forces.body2_mass_kg = m2;
  model.forces.restraints.swing_damping_Nms_per_rad = 3000.0;
  model.forces.restraints.torsion_stiffness_Nm_per_rad = 2.4e4;
  model.forces.restraints.torsion_damping_Nms_per_rad = 3000.0;
  const Eigen::Matrix3d J = SecondMomentsAboutA(model.mass.I_G2_2, m2, Eigen::Vector3d(0, 0, -2.0)) +
                            SecondMomentsAboutA(model.mass.I_G1_1, 14.0, Eigen::Vector3d::Zero());
  ASSERT_NEAR(J(0, 0), J(2, 2), 1e-12);

  BullWheelPathParameters p;
  p.speed_m_per_s = 2.6;
  p.rope_radius_m = 2.4;
  p.wrap_angle_rad = 2.6 * 60.0 / 2.4;  // 60 s on the wheel
  const BullWheelPath path(p);
  IntegratorSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.absolute_tolerance = 1e-12;
  settings.output_interval_s = 0.01;
  const PassageResult r = IntegratePassage(model, path, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), settings);
  const double Omega = 2.6 / 2.4;
  const double phi_eq = std::atan(-Omega * Omega * 2.4 / 9.81);
  // Average over the last 5 s: chi has no damper and keeps a small oscillation
  // (excited by Coriolis forces); its effect on phi is second order.
  double sum = 0.0;
  int n = 0;
  for (const PassageSample& s : r.samples)
    if (s.t_s > 55.0) {
      sum += s.q(0);
      ++n;
    }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(sum / n / phi_eq, 1.0, 1e-3) << "phi = " << sum / n << " rad, closed form " << phi_eq << " rad";
}

// The static pose on the straight rope by Newton on q'' = 0 (forward differences of q'').
Eigen::Vector3d StaticPose(const CarrierModel& model) {
  AccompanyingFrameState frame;
  frame.v_A_0 = Eigen::Vector3d(0.0, 2.6, 0.0);
  Eigen::Vector3d q(0.0, 0.0, 0.0);
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d f = EvaluateCarrier(model, frame, {}, q, Eigen::Vector3d::Zero()).q_ddot;
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d dq = Eigen::Vector3d::Zero();
      dq(j) = 1e-7;
      J.col(j) = (EvaluateCarrier(model, frame, {}, q + dq, Eigen::Vector3d::Zero()).q_ddot - f) / 1e-7;
    }
    const Eigen::Vector3d rhs = -f;
    q += J.lu().solve(rhs);
  }
  return q;
}

TEST(ChairAtRest, JointForceIsBodyTwoWeight) {
  CarrierModel model = AsymmetricModel();
  model.forces.restraints.rope_torsion_stiffness_Nm_per_rad = 6e3;
  const Eigen::Vector3d q = StaticPose(model);
  AccompanyingFrameState frame;
  frame.v_A_0 = Eigen::Vector3d(0.0, 2.6, 0.0);
  const CarrierEvaluation e = EvaluateCarrier(model, frame, {}, q, Eigen::Vector3d::Zero());
  EXPECT_LT(e.q_ddot.norm(), 1e-9);
  const JointForces j = ComputeJointForces(model, e);
  const double W2 = model.mass.body2_mass_kg * 9.81;
  const Eigen::Vector3d C_0 = e.kinematics.body1.R_0_i * j.C_1;
  EXPECT_NEAR(C_0.z(), W2, 1e-9 * W2);
  EXPECT_NEAR(C_0.x(), 0.0, 1e-9 * W2);
  EXPECT_NEAR(C_0.y(), 0.0, 1e-9 * W2);
  EXPECT_NEAR(j.C_1.norm(), W2, 1e-9 * W2);
  // The pin lets body 2 turn about x1 only: its weight's moment about C in the
  // other directions is carried by the joint, M_C = (p_G2 - p_C) x (W2 z0).
  const Eigen::Vector3d MC_static = (e.kinematics.G2.p_0 - e.kinematics.C.p_0).cross(Eigen::Vector3d(0, 0, W2));
  EXPECT_LT((e.kinematics.body1.R_0_i * j.MC_1 - MC_static).norm(), 1e-9 * W2);
  EXPECT_LT(std::abs(j.MC_1.x()), 1e-9 * W2);
  // The rope carries the whole weight.
  EXPECT_NEAR((e.kinematics.body1.R_0_i * j.A_1).z(), W2 + model.mass.grip_mass_kg * 9.81, 1e-9 * W2);
  // StaticChi agrees with the Newton solution.
  EXPECT_NEAR(StaticChi_rad(model.geometry, q(0), q(1)), q(2), 1e-9);
}

TEST(JointForces, PinMomentAndFreeRopeMomentsVanishToRoundOff) {
  CarrierModel model = AsymmetricModel();
  model.forces.restraints = {2.4e4, 300.0, 6e3, 100.0, 150.0};
  model.forces.liner = SpringCharacteristic(testing::SyntheticLinerTable(), "phi_rad", "M_Nm", "liner");
  // Both rings pressed at both states: the insert at phi = 0.3, the cushion at -0.3.
  testing::PlaceRingsWithSyntheticTables(&model, 0.3, -0.3);
  AccompanyingFrameState frame;
  frame.phase = PassagePhase::kBullWheel;
  frame.p_WA_W = Eigen::Vector3d(2.406, 0.0, 0.0);
  frame.w_0 = Eigen::Vector3d(0, 0, 2.6 / 2.4);
  frame.v_A_0 = Eigen::Vector3d(0.02, 2.6, 0);
  frame.a_A_0 = Eigen::Vector3d(1.5 - 2.6 * 2.6 / 2.4, 0.3, 0);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.1, 0.05, -0.1), Eigen::Vector3d(-0.25, -0.2, 0.3)}) {
    const Eigen::Vector3d q_dot(0.7, -1.2, 0.4);
    const CarrierEvaluation e = EvaluateCarrier(model, frame, ContactState::With({kHoldDownRingElement, kGuideRingElement}), q, q_dot);
    ASSERT_GT(e.loads.F_H_0.norm() + e.loads.F_P_0.norm(), 10.0);  // the rings do act
    const JointForces j = ComputeJointForces(model, e);
    EXPECT_LT(std::abs(j.MC_pin_axis_Nm), 1e-11 * j.MC_1.norm());
    EXPECT_LT(std::abs(j.MA_about_y0_Nm), 1e-11 * j.MA_1.norm());
    EXPECT_LT(std::abs(j.MA_about_z1_Nm), 1e-11 * j.MA_1.norm());
  }
}

TEST(EquationsOfMotion, MassMatrixIsTheKineticEnergyHessian) {
  const CarrierModel model = AsymmetricModel();
  const AccompanyingFrameState frame;  // K0 at rest: T = q'^T M q' / 2 exactly
  const Eigen::Vector3d q(0.2, -0.3, 0.4), q_dot(0.5, 1.5, -0.9);
  const CarrierEvaluation e = EvaluateCarrier(model, frame, {}, q, q_dot);
  const CarrierKinematics& k = e.kinematics;
  const double V = 9.81 * (model.mass.grip_mass_kg * k.G1.p_0.z() + model.mass.body2_mass_kg * k.G2.p_0.z());
  const double T = MechanicalEnergy_J(model, k, Eigen::Vector3d::Zero()) - V;
  EXPECT_NEAR(T, 0.5 * q_dot.dot(e.equations.M * q_dot), 1e-12 * T);
  EXPECT_LT((e.equations.M - e.equations.M.transpose()).norm(), 1e-12 * e.equations.M.norm());
}

TEST(EquationsOfMotion, GravityGeneralizedForceIsMinusThePotentialGradient) {
  const CarrierModel model = AsymmetricModel();
  const AccompanyingFrameState frame;
  const Eigen::Vector3d q(0.2, -0.3, 0.4);
  auto potential = [&](const Eigen::Vector3d& qq) {
    const CarrierConfiguration<double> c = CarrierConfigurationAt(model.geometry, qq);
    return 9.81 * (model.mass.grip_mass_kg * c.p_AG1_0.z() + model.mass.body2_mass_kg * c.p_AG2_0.z());
  };
  const CarrierEvaluation e = EvaluateCarrier(model, frame, {}, q, Eigen::Vector3d::Zero());
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dq = Eigen::Vector3d::Zero();
    dq(j) = 1e-6;
    const double fd = -(potential(q + dq) - potential(q - dq)) / 2e-6;
    EXPECT_NEAR(e.equations.q_e(j), fd, 1e-6 * std::max(1.0, std::abs(fd)));
  }
}

// The rate of change of the momentum-like quantity M q' along the motion:
// d/dt (dT/dq') - dT/dq = M q'' + k in a frame at rest; checks k against
// finite differences of the kinetic energy (Lagrange) for arbitrary q, q'.
TEST(EquationsOfMotion, VelocityTermsMatchLagrangeByFiniteDifferences) {
  const CarrierModel model = AsymmetricModel();
  const AccompanyingFrameState frame;
  auto kinetic = [&](const Eigen::Vector3d& q, const Eigen::Vector3d& qd) {
    const CarrierKinematics k = EvaluateCarrierKinematics(model.geometry, q, qd, frame);
    const double V = 9.81 * (model.mass.grip_mass_kg * k.G1.p_0.z() + model.mass.body2_mass_kg * k.G2.p_0.z());
    return MechanicalEnergy_J(model, k, Eigen::Vector3d::Zero()) - V;
  };
  const Eigen::Vector3d q(0.2, -0.3, 0.4), q_dot(0.5, 1.5, -0.9);
  const CarrierEvaluation e = EvaluateCarrier(model, frame, {}, q, q_dot);
  // With q'' = 0: d/dt(dT/dq') = (d/dtau) dT/dq'(q + q' tau, q') ; k = that - dT/dq.
  const double h = 1e-5;
  const auto dT_dqdot = [&](const Eigen::Vector3d& qq) {
    return CentralDifferenceGradient([&](const Eigen::VectorXd& qd) { return kinetic(qq, qd); }, q_dot, h);
  };
  const Eigen::VectorXd dT_dq =
      CentralDifferenceGradient([&](const Eigen::VectorXd& qq) { return kinetic(qq, q_dot); }, q, h);
  const Eigen::VectorXd ddt = CentralDifferenceJacobian(
      [&](const Eigen::VectorXd& tau) { return dT_dqdot(q + q_dot * tau(0)); }, Eigen::VectorXd::Zero(1), h);
  // The former per-component bound, now on the norm of the error (stricter
  // by at most sqrt(3)).
  EXPECT_TRUE(MatchesCentralDifferences(e.equations.k, ddt - dT_dq, 0.0, 1e-4 * std::max(1.0, e.equations.k.norm())));
}

}  // namespace
}  // namespace simchair::carrier_equations_of_motion_test
