// The Timoshenko frame element and the sparse solver against closed forms:
// cantilever tip deflection and rotation in both bending planes, twist and
// stretch, a clamped-clamped beam, rigid-body modes, and a mechanism.
#include "fe/frame_element.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "fe/linear_static_solver.h"

namespace simchair::frame_element_test {
namespace {

const FrameElementMaterial kSteel{210e9, 81e9};

BeamSection Rhs() {  // deliberately unequal planes
  return BeamSectionFromDesignation("RHS 120x80x6", 210.0 / (2 * 81.0) - 1.0, "test");
}

// A straight cantilever of n elements from the origin along `axis`, clamped at node 0.
FrameStructure Cantilever(int n, double L, const Eigen::Vector3d& axis, const Eigen::Vector3d& z_ref,
                          const BeamSection& section) {
  FrameStructure s;
  s.nodes_0.resize(n + 1, 3);
  for (int i = 0; i <= n; ++i) s.nodes_0.row(i) = (axis.normalized() * L * i / n).transpose();
  for (int i = 0; i < n; ++i) s.members.push_back({i, i + 1, 0, z_ref});
  s.sections = {section};
  s.material = kSteel;
  s.restrained.assign(static_cast<size_t>(s.dof_count()), false);
  for (int d = 0; d < 6; ++d) s.restrained[static_cast<size_t>(d)] = true;
  return s;
}

TEST(FrameElement, SymmetricWithSixRigidBodyModes) {
  const Eigen::Vector3d p1(0.3, -0.2, 0.5), p2(1.1, 0.4, 0.2);
  const FrameMatrix12 k = FrameElementGlobalStiffness(p1, p2, Eigen::Vector3d(0, 0, 1), Rhs(), kSteel);
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  // Rigid translations and small rotations about an arbitrary point give no force.
  const Eigen::Vector3d c(0.7, 0.1, -0.4);
  for (int mode = 0; mode < 6; ++mode) {
    Eigen::Matrix<double, 12, 1> u = Eigen::Matrix<double, 12, 1>::Zero();
    Eigen::Vector3d t = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    (mode < 3 ? t : w)(mode % 3) = 1.0;
    const Eigen::Vector3d nodes[2] = {p1, p2};
    for (int a = 0; a < 2; ++a) {
      u.segment<3>(6 * a) = t + w.cross(nodes[a] - c);
      u.segment<3>(6 * a + 3) = w;
    }
    EXPECT_LT((k * u).norm(), 1e-9 * k.norm() * u.norm()) << "mode " << mode;
  }
  // Positive semi-definite of rank 6.
  Eigen::SelfAdjointEigenSolver<FrameMatrix12> eig(k);
  const double largest = eig.eigenvalues().maxCoeff();
  int positive = 0;
  for (int i = 0; i < 12; ++i) {
    EXPECT_GT(eig.eigenvalues()(i), -1e-10 * largest);
    if (eig.eigenvalues()(i) > 1e-10 * largest) ++positive;
  }
  EXPECT_EQ(positive, 6);
}

// Tip loads on a skew cantilever in each local direction: Timoshenko closed
// forms delta = P L^3 / (3 E I) + P L / (G A_s), rotation = P L^2 / (2 E I),
// twist = T L / (G J), stretch = N L / (E A). The element is exact for a
// straight member, so 0.1 % is far looser than what it achieves (1e-9).
TEST(FrameElement, CantileverTipBothPlanesTwistAndStretch) {
  const BeamSection s = Rhs();
  const double L = 1.7, E = kSteel.youngs_modulus_Pa, G = kSteel.shear_modulus_Pa;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Vector3d z_ref(0.3, -0.5, 1.0);
  const FrameStructure beam = Cantilever(5, L, axis, z_ref, s);
  const Eigen::Matrix3d R_e_0 = FrameElementAxes(Eigen::Vector3d::Zero(), axis, z_ref);
  const Eigen::Vector3d x = R_e_0.row(0), y = R_e_0.row(1), z = R_e_0.row(2);
  const LinearStaticSolver solver(AssembleFrameStiffness(beam), beam.restrained);
  const Eigen::Index tip = 6 * 5;
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(beam.dof_count(), 4);
  const double P = 1000.0, T = 250.0;
  f.block<3, 1>(tip, 0) = P * y;       // bending about z (Iz, shear along y)
  f.block<3, 1>(tip, 1) = P * z;       // bending about y (Iy, shear along z)
  f.block<3, 1>(tip + 3, 2) = T * x;   // twist
  f.block<3, 1>(tip, 3) = P * x;       // stretch
  const Eigen::MatrixXd u = solver.Solve(f);

  const double v_expected = P * L * L * L / (3 * E * s.Iz_m4) + P * L / (G * s.shear_area_y_m2);
  const double w_expected = P * L * L * L / (3 * E * s.Iy_m4) + P * L / (G * s.shear_area_z_m2);
  EXPECT_NEAR(y.dot(u.block<3, 1>(tip, 0)) / v_expected, 1.0, 1e-9);
  EXPECT_NEAR(z.dot(u.block<3, 1>(tip + 3, 0)) / (P * L * L / (2 * E * s.Iz_m4)), 1.0, 1e-9);
  EXPECT_NEAR(z.dot(u.block<3, 1>(tip, 1)) / w_expected, 1.0, 1e-9);
  EXPECT_NEAR(-y.dot(u.block<3, 1>(tip + 3, 1)) / (P * L * L / (2 * E * s.Iy_m4)), 1.0, 1e-9);
  EXPECT_NEAR(x.dot(u.block<3, 1>(tip + 3, 2)) / (T * L / (G * s.J_m4)), 1.0, 1e-9);
  EXPECT_NEAR(x.dot(u.block<3, 1>(tip, 3)) / (P * L / (E * s.area_m2)), 1.0, 1e-9);
  // Loads in one plane do not move the other.
  EXPECT_LT(std::abs(z.dot(u.block<3, 1>(tip, 0))), 1e-9 * v_expected);
  EXPECT_LT(std::abs(y.dot(u.block<3, 1>(tip, 1))), 1e-9 * w_expected);
  // The two planes really differ (H = 120 mm along z).
  EXPECT_GT(v_expected / w_expected, 1.5);
}

// Without shear flexibility (huge shear area) the element is Euler-Bernoulli:
// the shear term is what the Timoshenko formula adds, not a discretisation error.
TEST(FrameElement, EulerBernoulliLimit) {
  BeamSection s = Rhs();
  s.shear_area_y_m2 = s.shear_area_z_m2 = 1e6;
  const double L = 0.45;
  const FrameStructure beam = Cantilever(1, L, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), s);
  const LinearStaticSolver solver(AssembleFrameStiffness(beam), beam.restrained);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(beam.dof_count(), 1);
  f(6 + 0, 0) = 1.0;  // global x = local z (reference vector)
  const Eigen::MatrixXd u = solver.Solve(f);
  EXPECT_NEAR(u(6, 0) / (L * L * L / (3 * kSteel.youngs_modulus_Pa * s.Iy_m4)), 1.0, 1e-6);
}

// Clamped-clamped beam, central load P: delta = P L^3/(192 E I) + P L/(4 G A_s).
TEST(FrameElement, ClampedClampedCentralLoad) {
  const BeamSection s = BeamSectionFromDesignation("CHS 114.3x5", 0.3, "test");
  const double L = 1.15, P = 5000.0, E = kSteel.youngs_modulus_Pa, G = kSteel.shear_modulus_Pa;
  FrameStructure beam = Cantilever(4, L, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), s);
  for (int d = 0; d < 6; ++d) beam.restrained[static_cast<size_t>(6 * 4 + d)] = true;
  const LinearStaticSolver solver(AssembleFrameStiffness(beam), beam.restrained);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(beam.dof_count(), 1);
  f(6 * 2 + 2, 0) = -P;
  const Eigen::MatrixXd u = solver.Solve(f);
  const double expected = P * L * L * L / (192 * E * s.Iy_m4) + P * L / (4 * G * s.shear_area_z_m2);
  EXPECT_NEAR(-u(6 * 2 + 2, 0) / expected, 1.0, 1e-9);
  EXPECT_NEAR(u(6 * 2 + 4, 0), 0.0, 1e-15);  // no rotation at mid-span by symmetry
  // Shear is not negligible for this span (~4 %): the reason for Timoshenko.
  EXPECT_GT(P * L / (4 * G * s.shear_area_z_m2) / expected, 0.02);
}

TEST(LinearStaticSolver, MechanismIsASolverError) {
  const BeamSection s = Rhs();
  FrameStructure beam = Cantilever(2, 1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), s);
  beam.restrained[3] = false;  // the root may twist: a mechanism
  EXPECT_THROW(LinearStaticSolver(AssembleFrameStiffness(beam), beam.restrained), SolverError);
}

TEST(FrameElement, DegenerateGeometryIsRejected) {
  const Eigen::Vector3d p(1, 2, 3);
  EXPECT_THROW(FrameElementAxes(p, p, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(FrameElementAxes(p, p + Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()),
               std::invalid_argument);
}

}  // namespace
}  // namespace simchair::frame_element_test
