// The peer's prescribed motion of K0 (peers/k0_prescribed_motion.h), derived
// separately from simchair's path (dynamics/bull_wheel_path.h): the two agree
// at a zero and at a finite transition length; with a finite one its
// derivatives are consistent and Omega rises continuously from 0 to v/R over
// the transition length.
#include "peers/k0_prescribed_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/support/finite_difference.h"

namespace simchair::peers {
namespace {

BullWheelPathParameters ReferenceLikeWheel() {
  BullWheelPathParameters w;
  w.speed_m_per_s = 2.6;
  w.rope_radius_m = 2.4;
  w.wrap_angle_rad = M_PI;
  w.straight_before_m = 5.0;
  w.straight_after_m = 12.0;
  w.lift_m = 0.006;
  w.ramp_length_m = 0.30;
  return w;
}

const MotionSegment& SegmentAt(const K0PrescribedMotion& motion, double t) {
  for (const MotionSegment& s : motion.segments())
    if (t >= s.t_begin_s && t <= s.t_end_s) return s;
  return motion.segments().back();
}

Eigen::Matrix2d Rz(double psi) {
  Eigen::Matrix2d r;
  r << std::cos(psi), -std::sin(psi), std::sin(psi), std::cos(psi);
  return r;
}

TEST(K0PrescribedMotion, WithoutTransitionIsSimchairsPath) {
  const BullWheelPathParameters w = ReferenceLikeWheel();
  const BullWheelPath simchair_path(w);
  const K0PrescribedMotion motion({w, 0.0});
  EXPECT_NEAR(motion.duration_s(), simchair_path.duration_s(), 1e-12);
  for (const PathSegment& segment : simchair_path.segments()) {
    for (int k = 0; k <= 20; ++k) {
      // Inside the segment (both programs have their breakpoints at the same places).
      const double t = segment.t_begin_s + (segment.t_end_s - segment.t_begin_s) * (0.001 + 0.998 * k / 20.0);
      const AccompanyingFrameState f = simchair_path.StateAt(segment, t);
      const MotionSegment& peer_segment = SegmentAt(motion, t);
      const PlanarMotion m = motion.At(peer_segment, t);
      EXPECT_EQ(peer_segment.on_wheel(), segment.phase == PassagePhase::kBullWheel) << t;
      EXPECT_NEAR(m.q(0), f.theta_rad, 1e-12) << t;
      EXPECT_NEAR(m.q_dot(0), f.w_0.z(), 1e-12) << t;
      EXPECT_NEAR(m.q_ddot(0), f.alpha_0.z(), 1e-12) << t;
      EXPECT_LT((m.q.tail<2>() - f.p_WA_W.head<2>()).norm(), 1e-12) << t;
      // simchair's v_A, a_A are in K0 axes: turn them into W.
      EXPECT_LT((m.q_dot.tail<2>() - Rz(f.theta_rad) * f.v_A_0.head<2>()).norm(), 1e-12) << t;
      EXPECT_LT((m.q_ddot.tail<2>() - Rz(f.theta_rad) * f.a_A_0.head<2>()).norm(), 1e-11) << t;
    }
  }
}

// With a finite transition too: simchair's BullWheelPath (issue 13) and this
// second derivation give the same heading, Omega, Omega-dot and motion of A.
TEST(K0PrescribedMotion, WithTheTransitionIsSimchairsPath) {
  BullWheelPathParameters w = ReferenceLikeWheel();
  w.transition_length_m = 0.30;
  const BullWheelPath simchair_path(w);
  const K0PrescribedMotion motion({w, 0.30});
  ASSERT_EQ(motion.segments().size(), simchair_path.segments().size());
  for (const PathSegment& segment : simchair_path.segments()) {
    for (int k = 0; k <= 20; ++k) {
      const double t = segment.t_begin_s + (segment.t_end_s - segment.t_begin_s) * (0.001 + 0.998 * k / 20.0);
      const AccompanyingFrameState f = simchair_path.StateAt(segment, t);
      const PlanarMotion m = motion.At(SegmentAt(motion, t), t);
      EXPECT_NEAR(m.q(0), f.theta_rad, 1e-12) << t;
      EXPECT_NEAR(m.q_dot(0), f.w_0.z(), 1e-12) << t;
      EXPECT_NEAR(m.q_ddot(0), f.alpha_0.z(), 1e-10) << t;
      EXPECT_LT((m.q.tail<2>() - f.p_WA_W.head<2>()).norm(), 1e-12) << t;
      EXPECT_LT((m.q_dot.tail<2>() - Rz(f.theta_rad) * f.v_A_0.head<2>()).norm(), 1e-12) << t;
      EXPECT_LT((m.q_ddot.tail<2>() - Rz(f.theta_rad) * f.a_A_0.head<2>()).norm(), 1e-11) << t;
    }
  }
}

TEST(K0PrescribedMotion, ChordHeadingIsConsistentAndTurnsOmegaOnOverTheTransition) {
  const BullWheelPathParameters w = ReferenceLikeWheel();
  const double L = 0.30, v = w.speed_m_per_s, Omega = v / w.rope_radius_m;
  const K0PrescribedMotion motion({w, L});
  const double h = 1e-5;
  for (const MotionSegment& segment : motion.segments()) {
    for (int k = 0; k <= 10; ++k) {
      const double t = segment.t_begin_s + (segment.t_end_s - segment.t_begin_s) * k / 10.0;
      const PlanarMotion m = motion.At(segment, t);
      const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, t);
      // Central differences, O(h^2) ~ 1e-10 relative to the derivatives here.
      const Eigen::MatrixXd q_dot_fd = testing::CentralDifferenceJacobian(
          [&](const Eigen::VectorXd& x) { return motion.At(segment, x(0)).q; }, at, h);
      const Eigen::MatrixXd q_ddot_fd = testing::CentralDifferenceJacobian(
          [&](const Eigen::VectorXd& x) { return motion.At(segment, x(0)).q_dot; }, at, h);
      EXPECT_TRUE(testing::MatchesCentralDifferences(m.q_dot, q_dot_fd, 0.0, 1e-7)) << t;
      EXPECT_TRUE(testing::MatchesCentralDifferences(m.q_ddot, q_ddot_fd, 0.0, 1e-6)) << t;
      EXPECT_GE(m.q_dot(0), -1e-12) << t;
      EXPECT_LE(m.q_dot(0), Omega * (1 + 1e-12)) << t;
    }
  }
  // q and q' continuous at every breakpoint (Omega no longer jumps), q'' finite.
  for (size_t i = 0; i + 1 < motion.segments().size(); ++i) {
    const MotionSegment &a = motion.segments()[i], &b = motion.segments()[i + 1];
    const PlanarMotion ma = motion.At(a, a.t_end_s), mb = motion.At(b, b.t_begin_s);
    EXPECT_LT((ma.q - mb.q).norm(), 1e-12) << a.t_end_s;
    EXPECT_LT((ma.q_dot - mb.q_dot).norm(), 1e-12) << a.t_end_s;
  }
  const double s_entry = w.straight_before_m, s_exit = s_entry + w.rope_radius_m * w.wrap_angle_rad;
  auto omega_at_s = [&](double s) { return motion.At(SegmentAt(motion, s / v), s / v).q_dot(0); };
  EXPECT_NEAR(omega_at_s(s_entry - 0.5 * L - 0.01), 0.0, 1e-15);
  EXPECT_NEAR(omega_at_s(s_entry + 0.5 * L + 0.01), Omega, 1e-12);
  EXPECT_GT(omega_at_s(s_entry), 0.3 * Omega);
  EXPECT_LT(omega_at_s(s_entry), 0.7 * Omega);
  EXPECT_NEAR(omega_at_s(s_exit + 0.5 * L + 0.01), 0.0, 1e-15);
  // A stays on the path (plus the lift on the arc), the heading ends at the wrap angle.
  const PlanarMotion end = motion.At(motion.segments().back(), motion.duration_s());
  EXPECT_NEAR(end.q(0), w.wrap_angle_rad, 1e-12);
}

TEST(K0PrescribedMotion, RejectsATransitionLongerThanTheArcOrNegative) {
  const BullWheelPathParameters w = ReferenceLikeWheel();
  EXPECT_THROW(K0PrescribedMotion({w, -0.1}), InputError);
  EXPECT_THROW(K0PrescribedMotion({w, 100.0}), InputError);
}

}  // namespace
}  // namespace simchair::peers
