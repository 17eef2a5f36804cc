// The path of A and K0, and the automatic-differentiation kinematics, against
// central finite differences of positions and rotations in the inertial wheel frame.
#include "dynamics/carrier_kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/error.h"
#include "dynamics/bull_wheel_path.h"
#include "dynamics_test_support.h"
#include "tests/support/finite_difference.h"

namespace simchair::carrier_kinematics_test {
namespace {

using testing::AsymmetricModel;
using testing::CentralDifferenceGradient;
using testing::CentralDifferenceJacobian;
using testing::MatchesCentralDifferences;

BullWheelPathParameters ReferencePath(double transition_length_m = 0.0) {
  BullWheelPathParameters p;
  p.transition_length_m = transition_length_m;
  p.speed_m_per_s = 2.6;
  p.rope_radius_m = 2.4;
  p.wrap_angle_rad = M_PI;
  p.straight_before_m = 5.0;
  p.straight_after_m = 12.0;
  p.lift_m = 0.006;
  p.ramp_length_m = 0.3;
  return p;
}

Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

TEST(QuinticSmoothstep, DerivativesMatchFiniteDifferences) {
  const double h = 1e-5;
  for (double u : {0.1, 0.37, 0.5, 0.81}) {
    const RampValue r = QuinticSmoothstep(u);
    const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, u);
    const auto h_of = [](const Eigen::VectorXd& x) { return QuinticSmoothstep(x(0)).h; };
    const auto dh_of = [](const Eigen::VectorXd& x) { return QuinticSmoothstep(x(0)).dh_du; };
    EXPECT_TRUE(MatchesCentralDifferences(Eigen::VectorXd::Constant(1, r.dh_du), CentralDifferenceGradient(h_of, at, h),
                                          0.0, 1e-8));
    EXPECT_TRUE(MatchesCentralDifferences(Eigen::VectorXd::Constant(1, r.d2h_du2),
                                          CentralDifferenceGradient(dh_of, at, h), 0.0, 1e-6));
  }
  EXPECT_DOUBLE_EQ(QuinticSmoothstep(0.0).h, 0.0);
  EXPECT_DOUBLE_EQ(QuinticSmoothstep(1.0).h, 1.0);
  EXPECT_DOUBLE_EQ(QuinticSmoothstep(0.5).h, 0.5);
}

TEST(BullWheelPath, SegmentsPhasesAndTimes) {
  const BullWheelPath path(ReferencePath());
  ASSERT_EQ(path.segments().size(), 5u);  // straight, ramp up, hold, ramp down, straight
  EXPECT_NEAR(path.t_entry_s(), 5.0 / 2.6, 1e-15);
  EXPECT_NEAR(path.t_exit_s(), (5.0 + 2.4 * M_PI) / 2.6, 1e-14);
  EXPECT_NEAR(path.duration_s(), (17.0 + 2.4 * M_PI) / 2.6, 1e-14);
  for (size_t i = 1; i < path.segments().size(); ++i)
    EXPECT_EQ(path.segments()[i].t_begin_s, path.segments()[i - 1].t_end_s);
  EXPECT_NEAR(path.segments()[1].t_end_s - path.segments()[1].t_begin_s, 0.3 / 2.6, 1e-15);
}

TEST(BullWheelPath, PositionIsContinuousAndVelocityIsRopeSpeedAtBoundaries) {
  const BullWheelPath path(ReferencePath());
  const auto& seg = path.segments();
  for (size_t i = 1; i < seg.size(); ++i) {
    const double t = seg[i].t_begin_s;
    const AccompanyingFrameState before = path.StateAt(seg[i - 1], t);
    const AccompanyingFrameState after = path.StateAt(seg[i], t);
    EXPECT_LT((before.p_WA_W - after.p_WA_W).norm(), 1e-12) << i;
    EXPECT_NEAR(before.lift_m, after.lift_m, 1e-15);
    EXPECT_NEAR(before.lift_rate_m_per_s, after.lift_rate_m_per_s, 1e-12);
    // The translational velocity of A is continuous too (only Omega jumps).
    EXPECT_LT((Rz(before.theta_rad) * before.v_A_0 - Rz(after.theta_rad) * after.v_A_0).norm(), 1e-12) << i;
  }
  // Omega switched on at entry and off at exit.
  EXPECT_EQ(path.StateAt(seg[0], path.t_entry_s()).w_0.norm(), 0.0);
  EXPECT_NEAR(path.StateAt(seg[1], path.t_entry_s()).w_0.z(), 2.6 / 2.4, 1e-15);
  EXPECT_EQ(path.StateAt(seg[4], path.t_exit_s()).w_0.norm(), 0.0);
}

TEST(BullWheelPath, VelocityAndAccelerationOfAAreExactDerivatives) {
  for (const double L : {0.0, 0.3}) {
  SCOPED_TRACE("transition length " + std::to_string(L));
  const BullWheelPath path(ReferencePath(L));
  const double h = 1e-5;
  for (const PathSegment& seg : path.segments()) {
    for (double f : {0.2, 0.5, 0.8}) {
      const double t = seg.t_begin_s + f * (seg.t_end_s - seg.t_begin_s);
      const AccompanyingFrameState s = path.StateAt(seg, t);
      const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, t);
      const auto state_at = [&](const Eigen::VectorXd& x) { return path.StateAt(seg, x(0)); };
      const Eigen::Matrix3d R_W0 = Rz(s.theta_rad);
      const Eigen::MatrixXd v_fd =
          CentralDifferenceJacobian([&](const Eigen::VectorXd& x) { return state_at(x).p_WA_W; }, at, h);
      EXPECT_TRUE(MatchesCentralDifferences(R_W0 * s.v_A_0, v_fd, 0.0, 1e-8));
      // A second difference, which the shared checker does not take.
      const Eigen::Vector3d p_plus = path.StateAt(seg, t + h).p_WA_W, p_minus = path.StateAt(seg, t - h).p_WA_W;
      const Eigen::Vector3d a_fd = (p_plus - 2 * s.p_WA_W + p_minus) / (h * h);
      EXPECT_LT((R_W0 * s.a_A_0 - a_fd).norm(), 2e-4);  // FD error ~ h^2 p'''' plus round-off eps/h^2
      const auto theta_of = [&](const Eigen::VectorXd& x) { return state_at(x).theta_rad; };
      EXPECT_TRUE(MatchesCentralDifferences(Eigen::VectorXd::Constant(1, s.w_0.z()),
                                            CentralDifferenceGradient(theta_of, at, h), 0.0, 1e-9));
      // Omega-dot (zero but on a transition) against differences of Omega.
      const auto omega_of = [&](const Eigen::VectorXd& x) { return state_at(x).w_0.z(); };
      EXPECT_TRUE(MatchesCentralDifferences(Eigen::VectorXd::Constant(1, s.alpha_0.z()),
                                            CentralDifferenceGradient(omega_of, at, h), 0.0, 1e-6));
      EXPECT_EQ(s.alpha_0.head<2>().norm(), 0.0);
    }
  }
  // The lift reaches its full value after the ramp and goes back to zero at exit.
  const double t_mid = 0.5 * (path.t_entry_s() + path.t_exit_s());
  for (const PathSegment& seg : path.segments()) {
    if (seg.t_begin_s <= t_mid && t_mid <= seg.t_end_s) {
      EXPECT_NEAR(path.StateAt(seg, t_mid).lift_m, 0.006, 1e-15);
    }
    if (seg.t_end_s == path.t_exit_s()) {
      EXPECT_NEAR(path.StateAt(seg, path.t_exit_s()).lift_m, 0.0, 1e-15);
    }
  }
  }
}

// The finite transition (docs/dynamics.md "Entry and exit"): Omega rises
// continuously from 0 to v/R over the last and first L/2 of travel around the
// entry and falls back likewise at exit; outside those windows K0 has A's own
// heading; the chord heading is the mean of the chord ends' angles on the arc.
TEST(BullWheelPath, FiniteTransitionTurnsK0ContinuouslyOverTheGripLength) {
  const double L = 0.3, v = 2.6, R = 2.4;
  const BullWheelPath path(ReferencePath(L));
  const BullWheelPath sudden(ReferencePath(0.0));
  const auto& seg = path.segments();
  // straight, transition (2 pieces), ramp up (after the transition's second half ends at 0.15 m), hold,
  // ramp down, transition (2 pieces), straight.
  EXPECT_EQ(seg.size(), 9u);
  EXPECT_NEAR(path.t_arrival_s(), path.t_entry_s() - 0.5 * L / v, 1e-15);
  EXPECT_EQ(sudden.t_arrival_s(), sudden.t_entry_s());
  for (size_t i = 1; i < seg.size(); ++i) {
    const double t = seg[i].t_begin_s;
    const AccompanyingFrameState before = path.StateAt(seg[i - 1], t), after = path.StateAt(seg[i], t);
    EXPECT_NEAR(before.w_0.z(), after.w_0.z(), 1e-12) << "Omega jumps at t = " << t;
    EXPECT_NEAR(before.theta_rad, after.theta_rad, 1e-12);
    EXPECT_FALSE(seg[i].frame_rate_jumps_at_begin);
  }
  const double Omega = v / R;
  auto state_at = [&](const BullWheelPath& p, double t) {
    for (const PathSegment& s : p.segments())
      if (s.t_begin_s <= t && t <= s.t_end_s) return p.StateAt(s, t);
    return p.StateAt(p.segments().back(), t);
  };
  // Before the transition and on the arc away from it: as the sudden switch.
  for (double t : {0.5 * path.t_arrival_s(), path.t_entry_s() + 1.0, path.t_exit_s() + 1.0}) {
    const AccompanyingFrameState a = state_at(path, t), b = state_at(sudden, t);
    EXPECT_NEAR(a.theta_rad, b.theta_rad, 1e-12) << t;
    EXPECT_NEAR(a.w_0.z(), b.w_0.z(), 1e-12) << t;
    EXPECT_LT((a.v_A_0 - b.v_A_0).norm(), 1e-12) << t;
    EXPECT_LT((a.a_A_0 - b.a_A_0).norm(), 1e-10) << t;
  }
  // Over the entry transition Omega rises monotonically from 0 to v/R.
  double previous = -1.0;
  for (int k = 0; k <= 20; ++k) {
    const double t = path.t_arrival_s() + k * (L / v) / 20.0;
    const double w = state_at(path, t).w_0.z();
    EXPECT_GE(w, previous - 1e-15);
    EXPECT_GE(w, -1e-15);
    EXPECT_LE(w, Omega + 1e-12);
    previous = w;
  }
  EXPECT_NEAR(state_at(path, path.t_arrival_s()).w_0.z(), 0.0, 1e-15);
  EXPECT_NEAR(state_at(path, path.t_entry_s() + 0.5 * L / v).w_0.z(), Omega, 1e-12);
  // Sudden switch: the segments after entry and exit are marked.
  int jumps = 0;
  for (const PathSegment& s : sudden.segments()) jumps += s.frame_rate_jumps_at_begin;
  EXPECT_EQ(jumps, 2);
}

TEST(BullWheelPath, BadInputIsAnInputError) {
  BullWheelPathParameters p = ReferencePath();
  p.speed_m_per_s = 0.0;
  EXPECT_THROW({ BullWheelPath path(p); }, InputError);
  p = ReferencePath();
  p.speed_m_per_s = -1.0;
  EXPECT_THROW({ BullWheelPath path(p); }, InputError);
  p = ReferencePath();
  p.ramp_length_m = 4.0;  // more than half the arc
  EXPECT_THROW({ BullWheelPath path(p); }, InputError);
  p = ReferencePath();
  p.ramp_length_m = 0.0;
  EXPECT_THROW({ BullWheelPath path(p); }, InputError);
}

// Inertial position (W) of the body points and rotations for q(t) = q + q' dt + q'' dt^2 / 2.
struct InertialPose {
  std::vector<Eigen::Vector3d> points;
  Eigen::Matrix3d R_W1, R_W2;
};

InertialPose PoseAt(const CarrierGeometry& g, const BullWheelPath& path, const PathSegment& seg, double t,
                    const Eigen::Vector3d& q) {
  const AccompanyingFrameState s = path.StateAt(seg, t);
  const CarrierConfiguration<double> c = CarrierConfigurationAt(g, q);
  const Eigen::Matrix3d R_W0 = Rz(s.theta_rad);
  InertialPose pose;
  for (const Eigen::Vector3d& p : {c.p_AG1_0, c.p_AC_0, c.p_AG2_0, c.p_AH_0, c.p_AP_0})
    pose.points.push_back(s.p_WA_W + R_W0 * p);
  pose.R_W1 = R_W0 * c.R_0_1;
  pose.R_W2 = R_W0 * c.R_0_2;
  return pose;
}

TEST(CarrierKinematics, JacobiansMatchCentralFiniteDifferences) {
  const CarrierGeometry g = AsymmetricModel().geometry;
  const Eigen::Vector3d q(0.31, -0.12, 0.27), q_dot(0.4, -0.7, 1.1);
  const AccompanyingFrameState frame;  // K0 at rest
  const CarrierKinematics k = EvaluateCarrierKinematics(g, q, q_dot, frame);
  const double h = 1e-6;
  const auto at = [&](const Eigen::VectorXd& x) { return CarrierConfigurationAt(g, Eigen::Vector3d(x)); };
  // The former per-column bound 1e-8, now on the Frobenius norm of the 3 x 3
  // error (stricter by at most sqrt(3)).
  using Configuration = CarrierConfiguration<double>;
  const std::pair<const PointKinematics*, Eigen::Vector3d Configuration::*> points[] = {
      {&k.G1, &Configuration::p_AG1_0}, {&k.C, &Configuration::p_AC_0}, {&k.G2, &Configuration::p_AG2_0},
      {&k.H, &Configuration::p_AH_0},   {&k.P, &Configuration::p_AP_0}};
  for (const auto& [point, p_AX_0] : points) {
    const Eigen::MatrixXd J_fd =
        CentralDifferenceJacobian([&](const Eigen::VectorXd& x) { return Eigen::Vector3d(at(x).*p_AX_0); }, q, h);
    EXPECT_TRUE(MatchesCentralDifferences(point->J_0, J_fd, 0.0, 1e-8));
  }
  // Angular-velocity Jacobian: column j = vee((dR/dq_j) R^T), from the
  // differences of the nine entries of R.
  const std::pair<const BodyKinematics*, Eigen::Matrix3d Configuration::*> bodies[] = {
      {&k.body1, &Configuration::R_0_1}, {&k.body2, &Configuration::R_0_2}};
  for (const auto& [body, R_0_i] : bodies) {
    const Eigen::MatrixXd dR_fd = CentralDifferenceJacobian(
        [&](const Eigen::VectorXd& x) { return Eigen::Matrix<double, 9, 1>::Map((at(x).*R_0_i).data()).eval(); }, q,
        h);
    Eigen::Matrix3d J_fd;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Matrix3d dR = Eigen::Matrix3d::Map(dR_fd.col(j).data());
      J_fd.col(j) = VeeOfSkewPart(dR * body->R_0_i.transpose());
    }
    EXPECT_TRUE(MatchesCentralDifferences(body->J_0, J_fd, 0.0, 1e-8));
  }
  // Known columns: phi turns about y0, beta about z1, chi about x1 (conventions).
  EXPECT_LT((k.body1.J_0.col(0) - Eigen::Vector3d::UnitY()).norm(), 1e-14);
  EXPECT_LT((k.body1.J_0.col(1) - k.body1.R_0_i.col(2)).norm(), 1e-14);
  EXPECT_LT(k.body1.J_0.col(2).norm(), 1e-14);
  EXPECT_LT((k.body2.J_0.col(2) - k.body1.R_0_i.col(0)).norm(), 1e-14);
}

// The inertial velocities and accelerations (J q'' + a*) against second
// differences of inertial positions, on every kind of segment (rotating K0,
// lift ramp with accelerating A).
TEST(CarrierKinematics, InertialAccelerationsMatchFiniteDifferencesOnEverySegment) {
  for (const double L : {0.0, 0.3}) {
  SCOPED_TRACE("transition length " + std::to_string(L));
  const CarrierGeometry g = AsymmetricModel().geometry;
  const BullWheelPath path(ReferencePath(L));
  const Eigen::Vector3d q(0.21, 0.08, -0.15), q_dot(-0.5, 0.9, 0.6), q_ddot(1.3, -2.1, 0.7);
  const double h = 1e-4;
  for (const PathSegment& seg : path.segments()) {
    const double t = 0.5 * (seg.t_begin_s + seg.t_end_s);
    const AccompanyingFrameState frame = path.StateAt(seg, t);
    const CarrierKinematics k = EvaluateCarrierKinematics(g, q, q_dot, frame);
    auto q_at = [&](double dt) { return Eigen::Vector3d(q + q_dot * dt + 0.5 * q_ddot * dt * dt); };
    const InertialPose p0 = PoseAt(g, path, seg, t, q);
    const InertialPose pp = PoseAt(g, path, seg, t + h, q_at(h));
    const InertialPose pm = PoseAt(g, path, seg, t - h, q_at(-h));
    const Eigen::Matrix3d R_W0 = Rz(frame.theta_rad);
    const PointKinematics* points[] = {&k.G1, &k.C, &k.G2, &k.H, &k.P};
    // Along the motion q(t + dt) = q_at(dt): first differences by the shared
    // checker, the second ones (which it does not take) by hand.
    const auto pose_after = [&](double dt) { return PoseAt(g, path, seg, t + dt, q_at(dt)); };
    for (int i = 0; i < 5; ++i) {
      const Eigen::Vector3d v_fd = CentralDifferenceJacobian(
          [&](const Eigen::VectorXd& dt) { return pose_after(dt(0)).points[i]; }, Eigen::VectorXd::Zero(1), h);
      const Eigen::Vector3d a_fd = (pp.points[i] - 2 * p0.points[i] + pm.points[i]) / (h * h);
      const Eigen::Vector3d v = R_W0 * (points[i]->J_0 * q_dot + (points[i]->v_0 - points[i]->J_0 * q_dot));
      EXPECT_LT((R_W0 * points[i]->v_0 - v_fd).norm(), 1e-6) << "segment " << seg.t_begin_s << " point " << i;
      EXPECT_LT((v - v_fd).norm(), 1e-6);
      EXPECT_LT((R_W0 * (points[i]->J_0 * q_ddot + points[i]->a_star_0) - a_fd).norm(), 2e-5)
          << "segment " << seg.t_begin_s << " point " << i;
    }
    // Angular velocity and acceleration of both bodies.
    const BodyKinematics* bodies[] = {&k.body1, &k.body2};
    const Eigen::Matrix3d* R[3][2] = {{&p0.R_W1, &p0.R_W2}, {&pp.R_W1, &pp.R_W2}, {&pm.R_W1, &pm.R_W2}};
    for (int b = 0; b < 2; ++b) {
      const auto R_W = [&](double dt) {
        const InertialPose pose = pose_after(dt);
        return Eigen::Matrix3d(b == 0 ? pose.R_W1 : pose.R_W2);
      };
      const auto omega_fd = [&](double dt) {
        // w at t + dt = vee(R' R^T), R' by central differences of the pose.
        const double e = 1e-5;
        const Eigen::MatrixXd dR = CentralDifferenceJacobian(
            [&](const Eigen::VectorXd& de) { return Eigen::Matrix<double, 9, 1>::Map(R_W(dt + de(0)).data()).eval(); },
            Eigen::VectorXd::Zero(1), e);
        return Eigen::Vector3d(VeeOfSkewPart(Eigen::Matrix3d::Map(dR.data()) * R_W(dt).transpose()));
      };
      (void)R;
      EXPECT_TRUE(MatchesCentralDifferences(R_W0 * bodies[b]->w_0, omega_fd(0.0), 0.0, 1e-7)) << "body " << b + 1;
      const Eigen::MatrixXd alpha_fd = CentralDifferenceJacobian(
          [&](const Eigen::VectorXd& dt) { return omega_fd(dt(0)); }, Eigen::VectorXd::Zero(1), h);
      EXPECT_TRUE(MatchesCentralDifferences(R_W0 * (bodies[b]->J_0 * q_ddot + bodies[b]->alpha_star_0), alpha_fd, 0.0,
                                            1e-4))
          << "body " << b + 1 << " segment " << seg.t_begin_s;
    }
  }
  }
}

}  // namespace
}  // namespace simchair::carrier_kinematics_test
