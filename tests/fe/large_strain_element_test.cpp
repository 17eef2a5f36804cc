// The 6-node total-Lagrangian triangle (fe/large_strain_element.h): force is
// the gradient of the element energy, the automatic tangent equals central
// finite differences of the force, rigid motions are stress free, and the
// reference volume is exact; plane strain and axisymmetric.
#include "fe/large_strain_element.h"
#include "tests/support/finite_difference.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace simchair::large_strain_element_test {
namespace {

const HyperelasticMaterial kMooneyRivlin{0.55e6, 0.14e6, 1.0e9};
const HyperelasticMaterial kNeoHookean{0.40e6, 0.0, 0.8e9};

// A distorted triangle with curved (moved) mid-side nodes, away from r = 0.
T6Coordinates SomeElement() {
  T6Coordinates X;
  X << 0.010, 0.002, 0.024, 0.004, 0.013, 0.019, 0.0172, 0.0025, 0.0190, 0.0118, 0.0118, 0.0103;
  return X;
}

T6Vector SomeDisplacement(double scale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  T6Vector u;
  for (int i = 0; i < 12; ++i) u(i) = scale * d(rng);
  return u;
}

class ElementTest : public ::testing::TestWithParam<std::tuple<PlanarKinematics, bool, int>> {};

TEST_P(ElementTest, ForceIsEnergyGradientAndTangentIsForceDerivative) {
  const auto [kin, mean_dilatation, material] = GetParam();
  const HyperelasticMaterial& m = material == 0 ? kMooneyRivlin : kNeoHookean;
  T6ReferenceData d;
  ASSERT_TRUE(MakeT6ReferenceData(SomeElement(), kin, &d));
  d.mean_dilatation = mean_dilatation;
  const T6Vector u = SomeDisplacement(1.5e-3);  // ~10 % strains
  T6Vector f;
  T6Matrix K;
  ASSERT_TRUE(T6ForceAndTangent(d, m, u, &f, &K));
  const Eigen::VectorXd f_fd = testing::CentralDifferenceGradient(
      [&](const Eigen::VectorXd& v) { return T6StrainEnergy(d, m, T6Vector(v)); }, u, 1e-8);
  for (int j = 0; j < 12; ++j) EXPECT_NEAR(f(j), f_fd(j), 1e-6 * f.norm()) << "dof " << j;
  const Eigen::MatrixXd K_fd = testing::CentralDifferenceJacobian(
      [&](const Eigen::VectorXd& v) {
        T6Vector fv;
        if (!T6ForceAndTangent(d, m, T6Vector(v), &fv, nullptr)) ADD_FAILURE() << "element inverted";
        return Eigen::VectorXd(fv);
      },
      u, 1e-8);
  EXPECT_TRUE(testing::MatchesCentralDifferences(K, K_fd, 1e-6));
  EXPECT_LT((K - K.transpose()).norm(), 1e-10 * K.norm());  // hyperelastic: symmetric
}

INSTANTIATE_TEST_SUITE_P(All, ElementTest,
                         ::testing::Combine(::testing::Values(PlanarKinematics::kPlaneStrain,
                                                              PlanarKinematics::kAxisymmetric),
                                            ::testing::Bool(), ::testing::Values(0, 1)));

// The two-field (u, p) form: f_u and v_e against central differences of the
// element functional Pi_e(u, p), its tangent K_uu and g = dv_e/du against
// central differences of f_u and v_e, and at p = K (theta_e - 1) it is the
// mean-dilatation element (same force, same condensed tangent K_uu + K/V g g^T).
class MixedElementTest : public ::testing::TestWithParam<std::tuple<PlanarKinematics, int>> {};

TEST_P(MixedElementTest, DerivativesMatchCentralDifferencesAndCondenseToMeanDilatation) {
  const auto [kin, material] = GetParam();
  const HyperelasticMaterial& m = material == 0 ? kMooneyRivlin : kNeoHookean;
  T6ReferenceData d;
  ASSERT_TRUE(MakeT6ReferenceData(SomeElement(), kin, &d));
  const T6Vector u = SomeDisplacement(1.5e-3);
  const double p = 0.7 * m.ShearModulus_Pa();  // any pressure: the derivatives hold for all
  T6MixedTangent t;
  ASSERT_TRUE(T6MixedForceAndTangent(d, m, u, p, &t));
  auto functional = [&](const T6Vector& v_u) {
    T6ReferenceData iso = d;  // W_iso part: the energy with K = 0 ...
    HyperelasticMaterial no_bulk = m;
    no_bulk.bulk_modulus_Pa = 0.0;
    T6Vector f;
    double v = 0.0;
    T6MixedInternalForce<double>(d, m, v_u, p, &f, &v);
    return T6StrainEnergy(iso, no_bulk, v_u) + p * (v - d.volume) - d.volume * p * p / (2.0 * m.bulk_modulus_Pa);
  };
  const double h = 1e-8;
  T6Matrix K_fd;
  T6Vector g_fd;
  for (int j = 0; j < 12; ++j) {
    T6Vector up = u, um = u, fp, fm;
    up(j) += h;
    um(j) -= h;
    EXPECT_NEAR(t.f_u(j), (functional(up) - functional(um)) / (2.0 * h), 1e-6 * t.f_u.norm()) << "dof " << j;
    double vp = 0.0, vm = 0.0;
    ASSERT_TRUE(T6MixedInternalForce<double>(d, m, up, p, &fp, &vp));
    ASSERT_TRUE(T6MixedInternalForce<double>(d, m, um, p, &fm, &vm));
    K_fd.col(j) = (fp - fm) / (2.0 * h);
    g_fd(j) = (vp - vm) / (2.0 * h);
  }
  EXPECT_LT((t.K_uu - K_fd).norm(), 1e-6 * t.K_uu.norm());
  EXPECT_LT((t.g - g_fd).norm(), 1e-6 * t.g.norm());
  EXPECT_LT((t.K_uu - t.K_uu.transpose()).norm(), 1e-10 * t.K_uu.norm());

  // The tangent is formed by the chain rule through F (Jet over the planar
  // F's components): it is the derivative that automatic differentiation of
  // the whole element in its 12 displacements gives, to round-off.
  using Jet12 = ceres::Jet<double, kT6Dofs>;
  Eigen::Matrix<Jet12, 12, 1> uj, fj;
  for (int i = 0; i < kT6Dofs; ++i) uj(i) = Jet12(u(i), i);
  Jet12 vj;
  ASSERT_TRUE(T6MixedInternalForce(d, m, uj, p, &fj, &vj));
  T6Matrix K_ad;
  for (int i = 0; i < kT6Dofs; ++i) K_ad.row(i) = fj(i).v.transpose();
  EXPECT_LT((t.K_uu - K_ad).norm(), 1e-12 * K_ad.norm());
  EXPECT_LT((t.g - vj.v).norm(), 1e-12 * vj.v.norm());
  EXPECT_NEAR(t.volume, vj.a, 1e-14 * d.volume);

  // At the consistent pressure the force is the mean-dilatation element's and
  // the condensed tangent is its tangent.
  const double p_consistent = m.bulk_modulus_Pa * (t.volume / d.volume - 1.0);
  T6MixedTangent c;
  ASSERT_TRUE(T6MixedForceAndTangent(d, m, u, p_consistent, &c));
  T6Vector f;
  T6Matrix K;
  ASSERT_TRUE(T6ForceAndTangent(d, m, u, &f, &K));
  EXPECT_LT((c.f_u - f).norm(), 1e-9 * f.norm());
  const T6Matrix K_condensed = c.K_uu + (m.bulk_modulus_Pa / d.volume) * c.g * c.g.transpose();
  EXPECT_LT((K_condensed - K).norm(), 1e-9 * K.norm());
}

INSTANTIATE_TEST_SUITE_P(All, MixedElementTest,
                         ::testing::Combine(::testing::Values(PlanarKinematics::kPlaneStrain,
                                                              PlanarKinematics::kAxisymmetric),
                                            ::testing::Values(0, 1)));

TEST(LargeStrainElement, PlaneRigidRotationIsStressFree) {
  T6ReferenceData d;
  ASSERT_TRUE(MakeT6ReferenceData(SomeElement(), PlanarKinematics::kPlaneStrain, &d));
  const double a = 0.7;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const T6Coordinates X = SomeElement();
  T6Vector u;
  for (int k = 0; k < 6; ++k) u.segment<2>(2 * k) = R * X.row(k).transpose() + Eigen::Vector2d(0.3, -0.1) - X.row(k).transpose();
  T6Vector f;
  ASSERT_TRUE(T6ForceAndTangent(d, kMooneyRivlin, u, &f, nullptr));
  EXPECT_LT(f.norm(), 1e-9 * kMooneyRivlin.ShearModulus_Pa() * 1e-2);
}

TEST(LargeStrainElement, AxisymmetricVerticalTranslationIsStressFree) {
  T6ReferenceData d;
  ASSERT_TRUE(MakeT6ReferenceData(SomeElement(), PlanarKinematics::kAxisymmetric, &d));
  T6Vector u = T6Vector::Zero();
  for (int k = 0; k < 6; ++k) u(2 * k + 1) = 0.004;
  T6Vector f;
  ASSERT_TRUE(T6ForceAndTangent(d, kNeoHookean, u, &f, nullptr));
  EXPECT_LT(f.norm(), 1e-9);
}

TEST(LargeStrainElement, ReferenceVolume) {
  const T6Coordinates X = SomeElement();
  T6ReferenceData plane, axi;
  ASSERT_TRUE(MakeT6ReferenceData(X, PlanarKinematics::kPlaneStrain, &plane));
  ASSERT_TRUE(MakeT6ReferenceData(X, PlanarKinematics::kAxisymmetric, &axi));
  // Straight-sided copy: area by the corner formula, volume by Pappus.
  T6Coordinates S = X;
  S.row(3) = 0.5 * (X.row(0) + X.row(1));
  S.row(4) = 0.5 * (X.row(1) + X.row(2));
  S.row(5) = 0.5 * (X.row(2) + X.row(0));
  T6ReferenceData straight, straight_axi;
  ASSERT_TRUE(MakeT6ReferenceData(S, PlanarKinematics::kPlaneStrain, &straight));
  ASSERT_TRUE(MakeT6ReferenceData(S, PlanarKinematics::kAxisymmetric, &straight_axi));
  const Eigen::Vector2d e1 = (S.row(1) - S.row(0)).transpose(), e2 = (S.row(2) - S.row(0)).transpose();
  const double area = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
  const double rc = (S(0, 0) + S(1, 0) + S(2, 0)) / 3.0;
  EXPECT_NEAR(straight.volume, area, 1e-15);
  EXPECT_NEAR(straight_axi.volume, 2.0 * std::numbers::pi * rc * area, 1e-14);
  EXPECT_GT(plane.volume, 0.0);
  EXPECT_GT(axi.volume, 0.0);
}

TEST(LargeStrainElement, InvertedElementIsRejected) {
  T6Coordinates X = SomeElement();
  X.row(1).swap(X.row(2));
  T6ReferenceData d;
  EXPECT_FALSE(MakeT6ReferenceData(X, PlanarKinematics::kPlaneStrain, &d));
}

}  // namespace
}  // namespace simchair::large_strain_element_test
