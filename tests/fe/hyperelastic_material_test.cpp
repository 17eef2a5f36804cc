// Closed-form checks of the neo-Hookean and Mooney-Rivlin stresses
// (fe/hyperelastic_material.h): the first Piola stress is the exact derivative
// of the energy, and homogeneous simple shear and plane-strain compression
// give the textbook stresses to 1e-8 relative.
#include "fe/hyperelastic_material.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/error.h"
#include "tests/support/finite_difference.h"

namespace simchair::hyperelastic_material_test {
namespace {

const HyperelasticMaterial kMooneyRivlin{0.55e6, 0.14e6, 1.0e9};
const HyperelasticMaterial kNeoHookean{0.40e6, 0.0, 0.8e9};

Eigen::Matrix3d SomeF() {
  Eigen::Matrix3d F;
  F << 1.21, 0.17, 0.0, -0.08, 0.86, 0.0, 0.0, 0.0, 1.04;
  return F;
}

double Energy(const HyperelasticMaterial& m, const Eigen::Matrix3d& F) {
  const double J = F.determinant();
  return IsochoricStrainEnergy(m, F) + 0.5 * m.bulk_modulus_Pa * (J - 1.0) * (J - 1.0);
}

TEST(HyperelasticMaterial, FirstPiolaIsTheDerivativeOfTheEnergy) {
  for (const auto& m : {kMooneyRivlin, kNeoHookean}) {
    const Eigen::Matrix3d F = SomeF();
    const Eigen::Matrix3d P = IsochoricFirstPiola<double>(m, F) +
                              VolumetricStress(m, F.determinant()) * Cofactor3<double>(F);
    // F as a column-major 9-vector.
    const Eigen::VectorXd dW_dF = testing::CentralDifferenceGradient(
        [&](const Eigen::VectorXd& v) { return Energy(m, Eigen::Map<const Eigen::Matrix3d>(v.data())); },
        Eigen::Map<const Eigen::VectorXd>(F.data(), 9), 1e-6);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(P(i, j), dW_dF(i + 3 * j), 1e-6 * P.norm()) << i << j;
  }
}

// The closed-form derivative dP/dF of P = P_iso + p cof F (all nine
// components of a general F, so every term of the formula is exercised) is
// what forward-mode automatic differentiation of the stress gives, to
// round-off, and the stress itself is P_iso + p cof F.
TEST(HyperelasticMaterial, FirstPiolaDerivativeIsTheAutomaticOne) {
  using Jet9 = ceres::Jet<double, 9>;
  std::array<std::array<int, 2>, 9> all{};
  for (int a = 0; a < 9; ++a) all[a] = {a % 3, a / 3};
  Eigen::Matrix3d F = SomeF();
  F(0, 2) = 0.05, F(2, 1) = -0.07, F(1, 2) = 0.03;
  const double p = 0.3e6;
  for (const auto& m : {kMooneyRivlin, kNeoHookean}) {
    Eigen::Matrix<double, 9, 1> P;
    Eigen::Matrix<double, 9, 9> A;
    ASSERT_TRUE(FirstPiolaAndDerivative<9>(m, F, p, all, &P, &A));
    Eigen::Matrix<Jet9, 3, 3> Fj = F.cast<Jet9>();
    for (int a = 0; a < 9; ++a) Fj(all[a][0], all[a][1]).v(a) = 1.0;
    const Eigen::Matrix<Jet9, 3, 3> Pj = IsochoricFirstPiola(m, Fj) + Jet9(p) * Cofactor3(Fj);
    Eigen::Matrix<double, 9, 9> A_ad;
    for (int a = 0; a < 9; ++a) {
      const Jet9& e = Pj(all[a][0], all[a][1]);
      EXPECT_NEAR(P(a), e.a, 1e-12 * std::abs(e.a) + 1e-6) << a;
      A_ad.row(a) = e.v.transpose();
    }
    EXPECT_LT((A - A_ad).norm(), 1e-12 * A_ad.norm());
    EXPECT_LT((A - A.transpose()).norm(), 1e-12 * A.norm());   // hyperelastic: major symmetry
  }
  Eigen::Matrix<double, 9, 1> P;
  Eigen::Matrix<double, 9, 9> A;
  EXPECT_FALSE(FirstPiolaAndDerivative<9>(kNeoHookean, -Eigen::Matrix3d::Identity(), p, all, &P, &A));
}

TEST(HyperelasticMaterial, CauchyFromPiolaMatchesTheLeftCauchyGreenForm) {
  for (const auto& m : {kMooneyRivlin, kNeoHookean}) {
    const Eigen::Matrix3d F = SomeF();
    const double J = F.determinant();
    const Eigen::Matrix3d P = IsochoricFirstPiola<double>(m, F) + VolumetricStress(m, J) * Cofactor3<double>(F);
    const Eigen::Matrix3d sigma = P * F.transpose() / J;
    EXPECT_LT((sigma - CauchyStress(m, F)).norm(), 1e-10 * sigma.norm());
  }
}

// Simple shear (J = 1): sigma_12 = 2 (C10 + C01) g, sigma_11 - sigma_22 =
// 2 (C10 + C01) g^2, sigma_22 - sigma_33 = -2 C01 g^2, tr sigma = 0
// (e.g. Ogden, Non-linear elastic deformations, sec. 5.2).
TEST(HyperelasticMaterial, SimpleShearClosedForm) {
  for (const auto& m : {kMooneyRivlin, kNeoHookean}) {
    for (double g : {0.1, 0.5, 1.3}) {
      Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
      F(0, 1) = g;
      const Eigen::Matrix3d P = IsochoricFirstPiola<double>(m, F) + VolumetricStress(m, 1.0) * Cofactor3<double>(F);
      const Eigen::Matrix3d s = P * F.transpose();
      const double c = m.c10_Pa + m.c01_Pa;
      const double s12 = 2.0 * c * g, d12 = 2.0 * c * g * g, d23 = -2.0 * m.c01_Pa * g * g;
      // From the differences and tr = 0: s33 = -(d12 + 2 d23) / 3 ... solve directly.
      const double s22 = (-d12 + d23) / 3.0 + 0.0, s11 = s22 + d12, s33 = s22 - d23;
      const double scale = std::abs(s12);
      EXPECT_NEAR(s(0, 1), s12, 1e-8 * scale);
      EXPECT_NEAR(s(1, 0), s12, 1e-8 * scale);
      EXPECT_NEAR(s(0, 0), s11, 1e-8 * scale);
      EXPECT_NEAR(s(1, 1), s22, 1e-8 * scale);
      EXPECT_NEAR(s(2, 2), s33, 1e-8 * scale);
      EXPECT_NEAR(s(0, 2), 0.0, 1e-8 * scale);
    }
  }
}

// Principal stretches: sigma_i = lambda_i / J dW/dlambda_i with W written in
// the stretches themselves (an independent code path, differentiated exactly).
template <typename T>
T EnergyInStretches(const HyperelasticMaterial& m, const T& l1, const T& l2, const T& l3) {
  using std::pow;
  const T J = l1 * l2 * l3;
  const T I1 = l1 * l1 + l2 * l2 + l3 * l3;
  const T I2 = l1 * l1 * l2 * l2 + l2 * l2 * l3 * l3 + l3 * l3 * l1 * l1;
  return m.c10_Pa * (pow(J, -2.0 / 3.0) * I1 - 3.0) + m.c01_Pa * (pow(J, -4.0 / 3.0) * I2 - 3.0) +
         0.5 * m.bulk_modulus_Pa * (J - 1.0) * (J - 1.0);
}

TEST(HyperelasticMaterial, PlaneStrainCompressionClosedForm) {
  using Jet = ceres::Jet<double, 3>;
  for (const auto& m : {kMooneyRivlin, kNeoHookean}) {
    for (double l2 : {0.9, 0.7, 0.5}) {
      const double l1 = 1.0 / l2 * (1.0 + 1e-4), l3 = 1.0;  // slight volume change
      const Jet W = EnergyInStretches<Jet>(m, Jet(l1, 0), Jet(l2, 1), Jet(l3, 2));
      const double J = l1 * l2 * l3;
      const Eigen::Vector3d exact(l1 / J * W.v[0], l2 / J * W.v[1], l3 / J * W.v[2]);
      const Eigen::Matrix3d F = Eigen::Vector3d(l1, l2, l3).asDiagonal();
      const Eigen::Matrix3d P = IsochoricFirstPiola<double>(m, F) + VolumetricStress(m, J) * Cofactor3<double>(F);
      const Eigen::Matrix3d s = P * F.transpose() / J;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s(i, i), exact(i), 1e-8 * exact.norm());
      EXPECT_NEAR(s(0, 1), 0.0, 1e-12 * exact.norm());
    }
  }
}

TEST(HyperelasticMaterial, SmallStrainShearModulus) {
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 1) = 1e-7;
  const Eigen::Matrix3d P = IsochoricFirstPiola<double>(kMooneyRivlin, F);
  EXPECT_NEAR(P(0, 1) / 1e-7, kMooneyRivlin.ShearModulus_Pa(), 1e-6 * kMooneyRivlin.ShearModulus_Pa());
}

TEST(HyperelasticMaterial, RejectsBadModuli) {
  RubberMaterial r;
  r.model = RubberMaterial::Model::kMooneyRivlin;
  r.c10_Pa = -0.5e6;
  r.c01_Pa = 0.1e6;
  r.bulk_modulus_Pa = 1e9;
  EXPECT_THROW(HyperelasticMaterialFrom(r, "rubbers.x"), InputError);
  try {
    HyperelasticMaterialFrom(r, "rubbers.x");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rubbers.x.c10"), std::string::npos) << e.what();
  }
  r.c10_Pa = 0.5e6;
  r.bulk_modulus_Pa = -1.0;
  EXPECT_THROW(HyperelasticMaterialFrom(r, "rubbers.x"), InputError);
  r.bulk_modulus_Pa = 1e9;
  r.c01_Pa = -1.0;
  EXPECT_THROW(HyperelasticMaterialFrom(r, "rubbers.x"), InputError);
  r.c01_Pa = 0.1e6;
  EXPECT_NO_THROW(HyperelasticMaterialFrom(r, "rubbers.x"));
}

}  // namespace
}  // namespace simchair::hyperelastic_material_test
