// The rings fixed to the wheel (issue 14; dynamics/hold_down_ring_contact.h,
// guide_ring_contact.h, cushion_force_table.h, core/ring_placement.h):
// closed-form geometry, the normal as the depth's gradient, the derived
// contact angles, the old phi-only model recovered without lift, beta and chi,
// the circle's effect of chi, the 2-D cushion table, and the lead-in ramp.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/ring_placement.h"
#include "dynamics/carrier_forces.h"
#include "dynamics/contact_elements.h"
#include "dynamics/wheel_radial_position.h"
#include "dynamics_test_support.h"
#include "stages/rubber_stage.h"
#include "tests/support/finite_difference.h"

namespace simchair::ring_contact_test {
namespace {

using testing::Deg;

// K0 on the arc at wheel angle theta with A at radius r_A (no transition).
AccompanyingFrameState ArcFrame(double theta, double r_A, double s_m = 0.0) {
  AccompanyingFrameState f;
  f.phase = PassagePhase::kBullWheel;
  f.theta_rad = theta;
  f.p_WA_W = Eigen::Vector3d(r_A * std::cos(theta), r_A * std::sin(theta), 0.0);
  f.s_m = s_m;
  return f;
}

TEST(WheelRadialPosition, TheWheelAxisIsWhereThePathPutsIt) {
  const AccompanyingFrameState f = ArcFrame(0.7, 2.406);
  EXPECT_LT((WheelAxisFromA_0(f) - Eigen::Vector3d(-2.406, 0.0, 0.0)).norm(), 1e-15);
  // A point off the plane y0 = 0 is further from the axis: the circle.
  const WheelRadialPosition w = RadialPositionOf(Eigen::Vector3d(-0.04, 0.17, -0.9), WheelAxisFromA_0(f));
  EXPECT_NEAR(w.rz.x(), std::hypot(2.406 - 0.04, 0.17), 1e-14);
  EXPECT_DOUBLE_EQ(w.rz.y(), -0.9);
  EXPECT_LT((w.e_r_0 - Eigen::Vector3d(2.366, 0.17, 0.0).normalized()).norm(), 1e-15);
}

TEST(HoldDownInsert, AHeadAtAKnownPlaceHasTheKnownDepthAlongTheKnownNormal) {
  HoldDownInsert insert;
  insert.point_rz = Eigen::Vector2d(2.5, -0.15);
  insert.normal_rad = Deg(30.0);
  const Eigen::Vector2d n(-std::cos(Deg(30.0)), -std::sin(Deg(30.0)));
  const AccompanyingFrameState f = ArcFrame(1.1, 2.406);
  // 4 mm into the insert against its normal, 3 mm along its surface, on the ray through A.
  const Eigen::Vector2d t(-n.y(), n.x());
  const Eigen::Vector2d rz = insert.point_rz - 0.004 * n + 0.003 * t;
  const Eigen::Vector3d p_AH_0(rz.x() - 2.406, 0.0, rz.y());
  const HoldDownContact c = HoldDownInsertContact(insert, p_AH_0, f);
  EXPECT_NEAR(c.depth_m, 0.004, 1e-14);
  EXPECT_LT((c.normal_0 - Eigen::Vector3d(n.x(), 0.0, n.y())).norm(), 1e-15);
  // Off the plane y0 = 0 the normal turns with the radial direction.
  const Eigen::Vector3d off(p_AH_0.x(), 0.3, p_AH_0.z());
  const HoldDownContact c2 = HoldDownInsertContact(insert, off, f);
  const Eigen::Vector3d e_r = Eigen::Vector3d(2.406 + off.x(), 0.3, 0.0).normalized();
  EXPECT_LT((c2.normal_0 - (n.x() * e_r + n.y() * Eigen::Vector3d::UnitZ())).norm(), 1e-15);
  EXPECT_NEAR(c2.depth_m, n.dot(insert.point_rz - Eigen::Vector2d(std::hypot(2.406 + off.x(), 0.3), off.z())), 1e-15);
}

// F n_0 is the work-conjugate force of the depth: n_0 = -grad_H d (central differences).
TEST(HoldDownInsert, TheNormalIsMinusTheDepthGradient) {
  HoldDownInsert insert;
  insert.point_rz = Eigen::Vector2d(2.510383, -0.146643);
  insert.normal_rad = Deg(35.444);
  const AccompanyingFrameState f = ArcFrame(0.4, 2.406);
  const Eigen::Vector3d p(0.11, 0.07, -0.14);
  const HoldDownContact c = HoldDownInsertContact(insert, p, f);
  const Eigen::VectorXd grad = testing::CentralDifferenceGradient(
      [&](const Eigen::VectorXd& x) { return HoldDownInsertContact(insert, Eigen::Vector3d(x), f).depth_m; }, p, 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(-grad(i), c.normal_0(i), 1e-8) << i;
}

// What the integrator relies on: the ring's generalized force J_H^T F n_0 is
// the virtual work of the insert force on the depth, -F(d) dd/dq, through the
// whole chain (the AD Jacobian of H, the wheel axis seen from K0, the cone's
// normal), at a state with lift, beta and chi (central differences in q).
TEST(HoldDownInsert, TheGeneralizedForceIsMinusTheForceTimesTheDepthGradientInQ) {
  CarrierModel model = testing::EmptyChairModel();
  testing::PlaceRingsWithSyntheticTables(&model, Deg(-11.0), Deg(9.0), 2.4, 0.006);
  const AccompanyingFrameState f = ArcFrame(0.6, 2.406);
  const Eigen::Vector3d q(Deg(-11.6), Deg(4.0), Deg(9.0)), q_dot = Eigen::Vector3d::Zero();
  const auto depth = [&](const Eigen::Vector3d& qq) {
    return HoldDownRingElement(model.forces).Depth_m(f, CarrierConfigurationAt(model.geometry, qq));
  };
  ASSERT_GT(depth(q), 0.0005);
  const CarrierKinematics k = EvaluateCarrierKinematics(model.geometry, q, q_dot, f);
  const AppliedLoads loads = EvaluateAppliedLoads(model.forces, f, ContactState::With({kHoldDownRingElement}), q, q_dot, k);
  const double F = model.forces.hold_down->Value(depth(q));
  ASSERT_GT(F, 10.0);
  EXPECT_DOUBLE_EQ(loads.hold_down_force_N, F);
  const Eigen::Vector3d Q_H = k.H.J_0.transpose() * loads.F_H_0;
  const Eigen::VectorXd dd_dq =
      testing::CentralDifferenceGradient([&](const Eigen::VectorXd& x) { return depth(Eigen::Vector3d(x)); }, q, 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(Q_H(i), -F * dd_dq(i), 1e-7 * F) << i;
}

// The cushion's depth at P: its horizontal gradient is -e_r_0 (F_h acts along
// the depth's direction), its vertical one -o / sqrt(reach^2 - o^2), the
// torus' slope (central differences against the closed form).
TEST(GuideRingCushion, TheDepthGradientIsTheRadialDirectionAndTheTorusSlope) {
  GuideRingCushion cushion{Eigen::Vector2d(2.24, -0.905), 0.12165};
  const AccompanyingFrameState f = ArcFrame(0.9, 2.406);
  const Eigen::Vector3d p(-0.05, 0.21, -0.89);
  const GuideRingContact c = GuideRingCushionContact(cushion, p, f);
  const double o = c.offset_m;
  ASSERT_NEAR(o, 0.015, 1e-12);
  const Eigen::Vector3d grad = testing::CentralDifferenceGradient(
      [&](const Eigen::VectorXd& x) { return GuideRingCushionContact(cushion, Eigen::Vector3d(x), f).depth_m; }, p, 1e-6);
  EXPECT_NEAR(-grad.x(), c.e_r_0.x(), 1e-8);
  EXPECT_NEAR(-grad.y(), c.e_r_0.y(), 1e-8);
  EXPECT_NEAR(grad.z(), -o / std::sqrt(0.12165 * 0.12165 - o * o), 1e-8);
}

TEST(GuideRingCushion, AnArmAtAKnownPlaceHasTheKnownOffsetAndDepth) {
  GuideRingCushion cushion{Eigen::Vector2d(2.24, -0.905), 0.12165};
  const AccompanyingFrameState f = ArcFrame(2.0, 2.406);
  // 15 mm above the tube centre, 3 mm inside first contact at that height.
  const double o = 0.015, touch = std::sqrt(0.12165 * 0.12165 - o * o);
  const Eigen::Vector3d p_AP_0(2.24 + touch - 0.003 - 2.406, 0.0, -0.905 + o);
  const GuideRingContact c = GuideRingCushionContact(cushion, p_AP_0, f);
  EXPECT_NEAR(c.offset_m, o, 1e-15);
  EXPECT_NEAR(c.depth_m, 0.003, 1e-14);
  EXPECT_LT((c.e_r_0 - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  // Passing over the cushion: no reach, depth = -(r - r_tube) < 0.
  EXPECT_LT(GuideRingCushionContact(cushion, Eigen::Vector3d(p_AP_0.x(), 0.0, -0.905 + 0.13), f).depth_m, 0.0);
}

// The reference: the derived contact angles against the hand calculation
// (data/reference/SOURCE.md: the positions were placed for -6.5 and 9 deg and
// rounded to 1 um), and the dynamics' depths zero there in the nominal state.
TEST(RingPlacement, DerivedContactAnglesOfTheReference) {
  const Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  const double tube = TubeOuterRadius_m(inst.guide_ring.steel.ring_section);
  const double phi_hd = inst.hold_down_ring.contact_angle_rad;
  const double phi_gr = NominalGuideRingContactAngle_rad(inst, tube);
  std::printf("derived contact angles: hold-down %.6f deg, guide ring %.6f deg\n", phi_hd / Deg(1.0),
              phi_gr / Deg(1.0));
  EXPECT_NEAR(phi_hd, Deg(-6.5), Deg(1e-3));
  EXPECT_NEAR(phi_gr, Deg(9.0), Deg(1e-3));
  EXPECT_DOUBLE_EQ(NominalHoldDownContactAngle_rad(inst), phi_hd);
  // Hand calculation of the head at -6.5 deg: H = Ry(-6.5 deg) (lever / |AC|) AC, A at 2.406 m.
  const double c = std::cos(Deg(-6.5)), s = std::sin(Deg(-6.5)), k = 0.18 / std::hypot(0.10, 0.22);
  const Eigen::Vector2d H(2.406 + k * (0.10 * c - 0.22 * s), k * (-0.10 * s - 0.22 * c));
  EXPECT_NEAR(H.x(), inst.hold_down_ring.insert_radius_m, 1e-6);
  EXPECT_NEAR(H.y(), inst.hold_down_ring.insert_height_m, 1e-6);
  // The dynamics at the derived angles in the nominal state (on the arc, the lift held).
  const SimulateOptions options;
  const LoadCase& lc = inst.FindLoadCase(6);
  const CarrierModel model = BuildCarrierModel(inst, lc, options, testing::SyntheticTables(inst));
  // 1.3 rad after the entry: past both rings' lead-ins.
  const AccompanyingFrameState f =
      ArcFrame(1.3, 2.406, inst.bull_wheel.straight_before_m + 1.3 * inst.bull_wheel.rope_radius_m);
  const ContactElements elements(model.forces);
  const auto at = [&](double phi) { return CarrierConfigurationAt(model.geometry, Eigen::Vector3d(phi, 0, 0)); };
  EXPECT_NEAR(elements[kHoldDownRingElement].Depth_m(f, at(phi_hd)), 0.0, 1e-12);
  EXPECT_NEAR(elements[kGuideRingElement].Depth_m(f, at(phi_gr)), 0.0, 1e-12);
  // Placing a ring at an angle and deriving the angle back is the identity.
  Installation moved = inst;
  PlaceHoldDownInsertAt(&moved, Deg(-6.5));
  PlaceGuideRingAt(&moved, Deg(7.25), tube);
  EXPECT_NEAR(moved.hold_down_ring.contact_angle_rad, Deg(-6.5), 1e-12);
  EXPECT_NEAR(NominalGuideRingContactAngle_rad(moved, tube), Deg(7.25), 1e-12);
}

TEST(RingPlacement, ARingThatIsPressedAtRestOrNeverReachedIsAnInputErrorNamingTheKeys) {
  Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  Installation pressed = inst;
  pressed.hold_down_ring.insert_radius_m -= 0.05;  // 50 mm inward: pressed with the chair hanging straight
  EXPECT_THROW(
      try { NominalHoldDownContactAngle_rad(pressed); } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("hold_down_ring.insert_radius"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("pressed already at phi = 0"), std::string::npos) << e.what();
        throw;
      },
      InputError);
  Installation far = inst;
  far.guide_ring.steel.radius_m -= 1.0;
  EXPECT_THROW(NominalGuideRingContactAngle_rad(far, 0.05715), InputError);
}

// Without lift, beta and chi the head and the arm move in the plane y0 = 0 on
// circles about A, and the rings' depths are the old model's to the closed
// form: the insert (normal along the head's path at phi_c) d = lever sin(phi_c
// - phi) against the old arc lever (phi_c - phi); the cushion d = (x_P(phi_c) -
// x_P(phi)) - (reach - sqrt(reach^2 - o^2)) against the old plane's first term.
TEST(RingPlacement, WithoutLiftBetaChiTheContactIsTheOldPhiOnlyOnesToTheClosedForm) {
  CarrierModel model = testing::EmptyChairModel();
  const double phi_hd = Deg(-11.0), phi_gr = Deg(9.0), R = 2.4;
  testing::PlaceRingsWithSyntheticTables(&model, phi_hd, phi_gr, R, 0.0);
  const AccompanyingFrameState f = ArcFrame(0.5, R);
  const double lever = (model.geometry.p_AC_1 + model.geometry.p_CH_2).norm();
  double worst_hd = 0.0, worst_moment = 0.0;
  for (double delta : {0.0, 0.001, 0.01, 0.03, 0.05}) {
    const double phi = phi_hd - delta;
    const CarrierConfiguration<double> c = CarrierConfigurationAt(model.geometry, Eigen::Vector3d(phi, 0, 0));
    const HoldDownContact h = HoldDownInsertContact(model.forces.hold_down_insert, c.p_AH_0, f);
    EXPECT_NEAR(h.depth_m, lever * std::sin(delta), 1e-14) << delta;
    if (delta > 0.0) worst_hd = std::max(worst_hd, std::abs(h.depth_m - lever * delta) / (lever * delta));
    // Moment about y0 of F n at H: lever cos(delta) F, the old one lever F.
    const double arm = c.p_AH_0.cross(h.normal_0).dot(Eigen::Vector3d::UnitY());
    EXPECT_NEAR(arm, lever * std::cos(delta), 1e-14) << delta;
    worst_moment = std::max(worst_moment, 1.0 - std::cos(delta));
  }
  std::printf("old phi-only vs new insert at depth up to 0.05 rad past contact: depth %.2e, lever %.2e relative\n",
              worst_hd, worst_moment);
  const Eigen::Vector3d P_c = CarrierConfigurationAt(model.geometry, Eigen::Vector3d(phi_gr, 0, 0)).p_AP_0;
  for (double delta : {0.0, 0.01, 0.05}) {
    const Eigen::Vector3d P = CarrierConfigurationAt(model.geometry, Eigen::Vector3d(phi_gr + delta, 0, 0)).p_AP_0;
    const GuideRingContact g = GuideRingCushionContact(model.forces.guide_ring_cushion, P, f);
    const double reach = model.forces.guide_ring_cushion.reach_m, o = P.z() - P_c.z();
    EXPECT_NEAR(g.offset_m, o, 1e-14);
    EXPECT_NEAR(g.depth_m, (P_c.x() - P.x()) - (reach - std::sqrt(reach * reach - o * o)), 1e-14) << delta;
  }
}

// chi = +-15 deg (LC6 at 2.6 m/s swings so far) moves the arm's point P along
// y0 by |p_CP| sin(chi): on the circle its radius grows by sqrt((R_A +
// x)^2 + y^2) - (R_A + x) ~ y^2 / 2r, which the old plane missed (the issue: ~7 mm).
TEST(GuideRingCushion, ChiMovesTheContactPointByWhatTheCircleGives) {
  const Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  const CarrierModel model = BuildCarrierModel(inst, inst.FindLoadCase(6), SimulateOptions{}, testing::SyntheticTables(inst));
  const AccompanyingFrameState f = ArcFrame(1.0, 2.406);
  for (double chi_deg : {-15.0, 15.0}) {
    const Eigen::Vector3d P = CarrierConfigurationAt(model.geometry, Eigen::Vector3d(Deg(9.0), 0, Deg(chi_deg))).p_AP_0;
    const WheelRadialPosition w = RadialPositionOf(P, WheelAxisFromA_0(f));
    const double on_plane = 2.406 + P.x();
    const double circle = w.rz.x() - on_plane;
    std::printf("chi %+.0f deg: P off the plane y0 = 0 by %.1f mm, its radius %.2f mm more than the plane's\n", chi_deg,
                1e3 * P.y(), 1e3 * circle);
    EXPECT_NEAR(circle, std::hypot(on_plane, P.y()) - on_plane, 1e-14);
    EXPECT_NEAR(circle, P.y() * P.y() / (2.0 * on_plane), 1e-2 * circle);  // its leading term
    EXPECT_GT(circle, 0.005);
    EXPECT_LT(circle, 0.009);
  }
}

CushionForceTable TwoOffsetTable(OutOfRange policy) {
  Eigen::VectorXd x(3), y(3);
  x << 0.0, 0.01, 0.02;
  std::vector<SpringCharacteristic> F_h, F_v;
  for (double o : {-0.02, 0.02}) {
    y << 0.0, 1000.0 * (1.0 + 10.0 * o), 3000.0 * (1.0 + 10.0 * o);
    F_h.emplace_back(x, y, OutOfRange::kLinearExtension, "F_h");
    y << 0.0, -50000.0 * o, -150000.0 * o;
    F_v.emplace_back(x, y, OutOfRange::kLinearExtension, "F_v");
  }
  return CushionForceTable({-0.02, 0.02}, F_h, F_v, policy, "cushion");
}

TEST(CushionForceTable, MonotoneCubicInDepthLinearInOffsetAndThePolicyBeyond) {
  const CushionForceTable t = TwoOffsetTable(OutOfRange::kLinearExtension);
  EXPECT_TRUE(t.has_offsets());
  // At a block: that block's curve; between: linear in the offset.
  EXPECT_NEAR(t.At(-0.02, 0.01).F_h_N, 800.0, 1e-9);
  EXPECT_NEAR(t.At(0.02, 0.01).F_v_N, -1000.0, 1e-9);
  EXPECT_NEAR(t.At(0.0, 0.01).F_h_N, 1000.0, 1e-9);
  EXPECT_NEAR(t.At(0.01, 0.02).F_v_N, -1500.0, 1e-9);
  // Beyond the offsets: the end blocks' line continued (linear policy) ...
  EXPECT_NEAR(t.At(0.03, 0.01).F_h_N, 1300.0, 1e-9);
  // ... or held (clamp), or refused by CheckCovers (error), naming the argument.
  EXPECT_NEAR(TwoOffsetTable(OutOfRange::kClamp).At(0.03, 0.01).F_h_N, 1200.0, 1e-9);
  const CushionForceTable strict = TwoOffsetTable(OutOfRange::kError);
  EXPECT_NO_THROW(strict.CheckCovers(0.019, 0.01, 1.0));
  try {
    strict.CheckCovers(0.025, 0.01, 1.5);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("offset_m reached 0.025"), std::string::npos) << e.what();
  }
  // Zero at first touch at every offset: the ring starts pushing from zero.
  for (double o : {-0.03, -0.02, 0.0, 0.013, 0.02, 0.04}) {
    EXPECT_EQ(t.At(o, 0.0).F_h_N, 0.0);
    EXPECT_EQ(t.At(o, 0.0).F_v_N, 0.0);
  }
}

TEST(CushionForceTable, ReadFromAGridOrACurve) {
  const SpringTable curve = testing::SyntheticGuideRingTable();
  const CushionForceTable one(curve, "curve");
  EXPECT_FALSE(one.has_offsets());
  EXPECT_EQ(one.At(-0.5, 0.02).F_h_N, one.At(0.5, 0.02).F_h_N);  // the same at every offset
  // A grid: two offsets' blocks of the same depths.
  Eigen::MatrixXd v(2 * curve.values.rows(), 6);
  for (Eigen::Index b = 0; b < 2; ++b)
    for (Eigen::Index i = 0; i < curve.values.rows(); ++i)
      v.row(b * curve.values.rows() + i) << (b == 0 ? -0.02 : 0.02), curve.values.row(i);
  SpringTable grid = testing::MakeTable({"offset_m", "depth_m", "F_res_N", "alpha_deg", "F_h_N", "F_v_N"}, v);
  const CushionForceTable two(grid, "grid");
  EXPECT_TRUE(two.has_offsets());
  EXPECT_DOUBLE_EQ(two.At(0.0, 0.02).F_h_N, one.At(0.0, 0.02).F_h_N);
  // Not a full grid: refused.
  grid.values(3, 1) += 1e-4;
  EXPECT_THROW(CushionForceTable(grid, "bad grid"), InputError);
}

TEST(HoldDownInsert, TheLeadInRisesSmoothlyFromClearToTheFullPosition) {
  HoldDownInsert insert;
  insert.clearance_m = 0.025;
  EXPECT_EQ(LeadInRetraction_m(insert, 0.0), 0.0);  // no lead-in: there from the entry instant
  EXPECT_EQ(LeadInRetraction_m(insert, -1.0), 0.0);
  insert.lead_in_rad = Deg(10.0);
  EXPECT_DOUBLE_EQ(LeadInRetraction_m(insert, 0.0), 0.025);
  EXPECT_DOUBLE_EQ(LeadInRetraction_m(insert, Deg(5.0)), 0.0125);
  EXPECT_EQ(LeadInRetraction_m(insert, Deg(10.0)), 0.0);
  EXPECT_EQ(LeadInRetraction_m(insert, Deg(30.0)), 0.0);
  // Rate and acceleration zero at both ends (the quintic smoothstep).
  const double h = 1e-6;
  for (double theta : {0.0, Deg(10.0)}) {
    const double at = LeadInRetraction_m(insert, theta);
    const double lo = LeadInRetraction_m(insert, theta - h), hi = LeadInRetraction_m(insert, theta + h);
    EXPECT_NEAR((hi - lo) / (2 * h), 0.0, 1e-9) << theta;
    EXPECT_NEAR((hi - 2 * at + lo) / (h * h), 0.0, 1e-3) << theta;
  }
  // The depth falls by the retraction (wheel angle from s: (s - s_entry) / R).
  insert.point_rz = Eigen::Vector2d(2.5, -0.15);
  insert.rope_radius_m = 2.4;
  insert.entry_s_m = 5.0;
  const Eigen::Vector3d p(0.1, 0.0, -0.14);
  HoldDownInsert full = insert;
  full.lead_in_rad = 0.0;
  const double s = 5.0 + 2.4 * Deg(2.5);
  const double retraction = LeadInRetraction_m(insert, Deg(2.5));
  EXPECT_NEAR(HoldDownInsertContact(full, p, ArcFrame(Deg(2.5), 2.406, s)).depth_m -
                  HoldDownInsertContact(insert, p, ArcFrame(Deg(2.5), 2.406, s)).depth_m,
              retraction, 1e-15);
  EXPECT_GT(retraction, 0.02);
}

}  // namespace
}  // namespace simchair::ring_contact_test
