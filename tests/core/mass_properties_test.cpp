// Mass properties against hand calculations: a point mass, a parallel-axis
// shift, and the reference load case 6 written out term by term.
#include "core/mass_properties.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace simchair::mass_properties_test {
namespace {

constexpr double kTight = 1e-12;

TEST(MassProperties, PointMassInertiaAboutOrigin) {
  const Eigen::Vector3d r(0.3, -0.4, 1.2);
  const Eigen::Matrix3d I = ShiftInertia(Eigen::Matrix3d::Zero(), 2.0, r);
  // I_xx = m (y^2 + z^2), I_xy = -m x y, ...
  EXPECT_NEAR(I(0, 0), 2.0 * (0.16 + 1.44), kTight);
  EXPECT_NEAR(I(1, 1), 2.0 * (0.09 + 1.44), kTight);
  EXPECT_NEAR(I(2, 2), 2.0 * (0.09 + 0.16), kTight);
  EXPECT_NEAR(I(0, 1), -2.0 * 0.3 * -0.4, kTight);
  EXPECT_NEAR(I(0, 2), -2.0 * 0.3 * 1.2, kTight);
  EXPECT_NEAR(I(1, 2), -2.0 * -0.4 * 1.2, kTight);
}

TEST(MassProperties, CombineTwoPointMassesGivesRodInertia) {
  // Two 1 kg masses at +-L/2 on x: I_G = diag(0, 2 (L/2)^2, 2 (L/2)^2).
  const double L = 0.8;
  const MassProperties a{1.0, {L / 2, 0, 0}, Eigen::Matrix3d::Zero(),
                         ShiftInertia(Eigen::Matrix3d::Zero(), 1.0, {L / 2, 0, 0})};
  const MassProperties b{1.0, {-L / 2, 0, 0}, Eigen::Matrix3d::Zero(),
                         ShiftInertia(Eigen::Matrix3d::Zero(), 1.0, {-L / 2, 0, 0})};
  const MassProperties sum = Combine(a, b);
  EXPECT_NEAR(sum.mass_kg, 2.0, kTight);
  EXPECT_NEAR(sum.p_OG.norm(), 0.0, kTight);
  EXPECT_NEAR(sum.I_G(0, 0), 0.0, kTight);
  EXPECT_NEAR(sum.I_G(1, 1), 2 * L * L / 4, kTight);
  // Shifted origin: the same body seen from O' = G + (0, 0, 1) (Steiner).
  const Eigen::Matrix3d I_shifted = ShiftInertia(sum.I_G, sum.mass_kg, {0, 0, -1.0});
  EXPECT_NEAR(I_shifted(0, 0), 0.0 + 2.0 * 1.0, kTight);
  EXPECT_NEAR(I_shifted(1, 1), 2 * L * L / 4 + 2.0 * 1.0, kTight);
  EXPECT_NEAR(I_shifted(2, 2), 2 * L * L / 4, kTight);
}

TEST(MassProperties, ReferenceLoadCase6ByHand) {
  const Installation inst =
      LoadInstallation(std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml");
  const MassProperties body2 = CarrierBody2MassProperties(inst, inst.FindLoadCase(6));
  // Hanger + chair: 159.13 kg at (-0.1053, 0, -1.95) from C, I = diag(40, 58, 52).
  // Four passengers of 77.5 kg at x = 0.81, 0.27, -0.27, -0.81, y = 0.10, z = -1.80
  // from A; C = (0.10, 0, -0.22) from A, so from C: x - 0.10, 0.10, -1.58.
  // Own inertia diag(7, 7, 2.5) x 77.5/80 each.
  const double mh = 159.13, mp = 77.5, s = 77.5 / 80.0;
  const double xs[4] = {0.71, 0.17, -0.37, -0.91};
  const double m = mh + 4 * mp;
  EXPECT_NEAR(body2.mass_kg, 469.13, 1e-9);
  double mx = mh * -0.1053, my = 0, mz = mh * -1.95;
  for (double x : xs) mx += mp * x, my += mp * 0.10, mz += mp * -1.58;
  EXPECT_NEAR(body2.p_OG.x(), mx / m, 1e-12);
  EXPECT_NEAR(body2.p_OG.y(), my / m, 1e-12);
  EXPECT_NEAR(body2.p_OG.z(), mz / m, 1e-12);
  // About C.
  double Ixx = 40 + mh * (1.95 * 1.95), Iyy = 58 + mh * (0.1053 * 0.1053 + 1.95 * 1.95),
         Izz = 52 + mh * (0.1053 * 0.1053), Ixz = -mh * (-0.1053 * -1.95), Iyz = 0, Ixy = 0;
  for (double x : xs) {
    Ixx += 7 * s + mp * (0.01 + 1.58 * 1.58);
    Iyy += 7 * s + mp * (x * x + 1.58 * 1.58);
    Izz += 2.5 * s + mp * (x * x + 0.01);
    Ixy += -mp * x * 0.10;
    Ixz += -mp * x * -1.58;
    Iyz += -mp * 0.10 * -1.58;
  }
  EXPECT_NEAR(body2.I_O(0, 0), Ixx, 1e-9);
  EXPECT_NEAR(body2.I_O(1, 1), Iyy, 1e-9);
  EXPECT_NEAR(body2.I_O(2, 2), Izz, 1e-9);
  EXPECT_NEAR(body2.I_O(0, 1), Ixy, 1e-9);
  EXPECT_NEAR(body2.I_O(0, 2), Ixz, 1e-9);
  EXPECT_NEAR(body2.I_O(1, 2), Iyz, 1e-9);
  EXPECT_NEAR(body2.I_O(2, 1), Iyz, 1e-9);
  // About the centre of mass: Steiner backwards.
  const Eigen::Vector3d g = body2.p_OG;
  EXPECT_NEAR(body2.I_G(0, 0), Ixx - m * (g.y() * g.y() + g.z() * g.z()), 1e-9);
  EXPECT_NEAR(body2.I_G(0, 2), Ixz + m * g.x() * g.z(), 1e-9);
}

TEST(MassProperties, StaticPoseOfSymmetricAndOffsetLoads) {
  const Installation inst =
      LoadInstallation(std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml");
  // LC1: the file places the empty chair's centre of mass under A.
  const StaticPose empty = StaticPoseOnStraightRope(inst, inst.FindLoadCase(1));
  EXPECT_NEAR(empty.phi_rad, 0.0, 1e-4);
  EXPECT_NEAR(empty.chi_rad, 0.0, 1e-12);
  EXPECT_NEAR(empty.total_mass_kg, 173.13, 1e-9);
  // LC3: 80 kg outside (x > 0) swings the chair's lower part inside: phi > 0,
  // and the posed centre of mass lies under A.
  const LoadCase& lc3 = inst.FindLoadCase(3);
  const StaticPose pose = StaticPoseOnStraightRope(inst, lc3);
  EXPECT_GT(pose.phi_rad, 0.0);
  const MassProperties grip = GripMassProperties(inst);
  const MassProperties body2 = CarrierBody2MassProperties(inst, lc3);
  const double c = std::cos(pose.chi_rad), s = std::sin(pose.chi_rad);
  const Eigen::Vector3d r(body2.p_OG.x(), c * body2.p_OG.y() - s * body2.p_OG.z(),
                          s * body2.p_OG.y() + c * body2.p_OG.z());
  EXPECT_NEAR(r.y(), 0.0, 1e-12);  // body 2 under C
  const Eigen::Vector3d g = (grip.mass_kg * grip.p_OG + body2.mass_kg * (inst.grip.p_AC_1 + r)) / pose.total_mass_kg;
  EXPECT_NEAR(std::cos(pose.phi_rad) * g.x() + std::sin(pose.phi_rad) * g.z(), 0.0, 1e-12);  // under A
}

}  // namespace
}  // namespace simchair::mass_properties_test
