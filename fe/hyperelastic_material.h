// Compressible isotropic hyperelastic rubber of the hold-down insert and the
// guide-ring cushion (paper: "hyperelastic material behaviour", Figs. 7-9 and
// 13-14). Strain energy per reference volume, split into an isochoric and a
// volumetric part in the ABAQUS/CalculiX convention (so the CalculiX peer model
// uses literally the same material, D1 = 2/K):
//
//   W(F) = C10 (I1b - 3) + C01 (I2b - 3) + K/2 (J - 1)^2
//   I1b = J^(-2/3) tr C,  I2b = J^(-4/3) (tr(C)^2 - tr(C^2)) / 2,  C = F^T F,  J = det F
//
// neo-Hookean is C01 = 0. Small-strain shear modulus mu = 2 (C10 + C01).
// The isochoric first Piola-Kirchhoff stress is templated on the scalar so that
// element tangents are exact derivatives (ceres::Jet); the locking remedy (the
// element-constant dilatation) lives in the element, large_strain_element.h.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <Eigen/LU>  // determinant()
#include <string>

#include "core/installation_parameters.h"

namespace simchair {

struct HyperelasticMaterial {
  double c10_Pa = 0.0;
  double c01_Pa = 0.0;            // 0 for neo-Hookean
  double bulk_modulus_Pa = 0.0;   // K of the volumetric term K/2 (J-1)^2
  double ShearModulus_Pa() const { return 2.0 * (c10_Pa + c01_Pa); }
};

// Validates a material of the installation file: c10 > 0, c01 >= 0 (0 for
// neo-Hookean), K >= kMinimumBulkToShearModulus x mu (nearly incompressible;
// core/installation_parameters.h, the bound the file's reader checks too).
// `key` names the table for the error message, e.g. "rubbers.hold_down_rubber".
HyperelasticMaterial HyperelasticMaterialFrom(const RubberMaterial& rubber, const std::string& key);

template <typename T>
T Determinant3(const Eigen::Matrix<T, 3, 3>& A) {
  return A(0, 0) * (A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1)) -
         A(0, 1) * (A(1, 0) * A(2, 2) - A(1, 2) * A(2, 0)) +
         A(0, 2) * (A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0));
}

// det(A) A^{-T}: the cofactor matrix (derivative of det A with respect to A).
template <typename T>
Eigen::Matrix<T, 3, 3> Cofactor3(const Eigen::Matrix<T, 3, 3>& A) {
  Eigen::Matrix<T, 3, 3> c;
  c(0, 0) = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
  c(0, 1) = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2);
  c(0, 2) = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0);
  c(1, 0) = A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2);
  c(1, 1) = A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0);
  c(1, 2) = A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1);
  c(2, 0) = A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1);
  c(2, 1) = A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2);
  c(2, 2) = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  return c;
}

// Isochoric part of W (without the volumetric term).
template <typename T>
T IsochoricStrainEnergy(const HyperelasticMaterial& m, const Eigen::Matrix<T, 3, 3>& F) {
  using std::pow;
  const Eigen::Matrix<T, 3, 3> C = F.transpose() * F;
  const T J = Determinant3(F);
  const T I1 = C.trace();
  const T I2 = T(0.5) * (I1 * I1 - (C * C).trace());
  return T(m.c10_Pa) * (pow(J, -2.0 / 3.0) * I1 - T(3.0)) +
         T(m.c01_Pa) * (pow(J, -4.0 / 3.0) * I2 - T(3.0));
}

// The first Piola stress of the two-field form, P = P_iso(F) + p cof(F), and
// its derivative in closed form, dP_iJ/dF_kL, for the components (i, J) and
// (k, L) listed in `components` (a planar element's few). With H = F^-T,
// C = F^T F, b = F F^T, G = I1 F - F C:
//   d(J^-2/3 (2F - 2/3 I1 H))_iJ = J^-2/3 [2 d_ik d_JL - 4/3 F_kL H_iJ + 2/3 I1 H_kJ H_iL]
//                                   - 2/3 H_kL J^-2/3 (2F - 2/3 I1 H)_iJ,
//   d(J^-4/3 (2G - 4/3 I2 H))_iJ = J^-4/3 [2 dG_iJ - 8/3 G_kL H_iJ + 4/3 I2 H_kJ H_iL]
//                                   - 4/3 H_kL J^-4/3 (2G - 4/3 I2 H)_iJ,
//     dG_iJ = 2 F_kL F_iJ + I1 d_ik d_JL - d_ik C_LJ - F_iL F_kJ - b_ik d_JL,
//   d(p J H)_iJ = p J (H_kL H_iJ - H_kJ H_iL).
// It replaces forward-mode differentiation of IsochoricFirstPiola in the
// planar elements' tangent (tests/fe/hyperelastic_material_test.cpp and the
// element tests compare it with automatic differentiation to round-off).
// False where det F <= 0.
template <int N>
bool FirstPiolaAndDerivative(const HyperelasticMaterial& m, const Eigen::Matrix3d& F, double p_Pa,
                             const std::array<std::array<int, 2>, N>& components, Eigen::Matrix<double, N, 1>* P,
                             Eigen::Matrix<double, N, N>* A) {
  const double J = Determinant3(F);
  if (!(J > 0.0)) return false;
  const Eigen::Matrix3d H = Cofactor3(F) / J;
  const Eigen::Matrix3d C = F.transpose() * F;
  const Eigen::Matrix3d b = F * F.transpose();
  const Eigen::Matrix3d FC = F * C;
  const double I1 = C.trace();
  const double I2 = 0.5 * (I1 * I1 - (C * C).trace());
  const double j23 = std::cbrt(1.0 / (J * J));
  const double j43 = j23 * j23;
  const Eigen::Matrix3d G = I1 * F - FC;
  const Eigen::Matrix3d X = 2.0 * F - (2.0 / 3.0) * I1 * H;     // J^2/3 dI1b/dF
  const Eigen::Matrix3d Y = 2.0 * G - (4.0 / 3.0) * I2 * H;     // J^4/3 dI2b/dF
  const double c10 = m.c10_Pa * j23, c01 = m.c01_Pa * j43, pJ = p_Pa * J;
  for (int a = 0; a < N; ++a) {
    const int i = components[a][0], Jc = components[a][1];
    (*P)(a) = c10 * X(i, Jc) + c01 * Y(i, Jc) + pJ * H(i, Jc);
    for (int c = 0; c < N; ++c) {
      const int k = components[c][0], L = components[c][1];
      const double d_ik = i == k ? 1.0 : 0.0, d_JL = Jc == L ? 1.0 : 0.0;
      const double HH = H(k, Jc) * H(i, L);
      double v = c10 * (2.0 * d_ik * d_JL - (4.0 / 3.0) * F(k, L) * H(i, Jc) + (2.0 / 3.0) * I1 * HH -
                        (2.0 / 3.0) * H(k, L) * X(i, Jc));
      if (m.c01_Pa != 0.0) {
        const double dG = 2.0 * F(k, L) * F(i, Jc) + I1 * d_ik * d_JL - d_ik * C(L, Jc) - F(i, L) * F(k, Jc) -
                          b(i, k) * d_JL;
        v += c01 * (2.0 * dG - (8.0 / 3.0) * G(k, L) * H(i, Jc) + (4.0 / 3.0) * I2 * HH -
                    (4.0 / 3.0) * H(k, L) * Y(i, Jc));
      }
      (*A)(a, c) = v + pJ * (H(k, L) * H(i, Jc) - HH);
    }
  }
  return true;
}

// dU/dJ of the volumetric term U(J) = K/2 (J-1)^2: minus the hydrostatic pressure.
template <typename T>
T VolumetricStress(const HyperelasticMaterial& m, const T& J) {
  return T(m.bulk_modulus_Pa) * (J - T(1.0));
}

// P_iso = d(isochoric W)/dF:
//   dI1b/dF = J^(-2/3) (2F - 2/3 I1 F^-T),  dI2b/dF = J^(-4/3) (2(I1 F - F C) - 4/3 I2 F^-T).
template <typename T>
Eigen::Matrix<T, 3, 3> IsochoricFirstPiola(const HyperelasticMaterial& m, const Eigen::Matrix<T, 3, 3>& F) {
  using std::pow;
  const Eigen::Matrix<T, 3, 3> C = F.transpose() * F;
  const Eigen::Matrix<T, 3, 3> cof = Cofactor3(F);
  const T J = Determinant3(F);
  const Eigen::Matrix<T, 3, 3> F_invT = cof / J;
  const T I1 = C.trace();
  const T I2 = T(0.5) * (I1 * I1 - (C * C).trace());
  const T j23 = pow(J, -2.0 / 3.0);
  Eigen::Matrix<T, 3, 3> P = (T(m.c10_Pa) * j23) * (T(2.0) * F - (T(2.0 / 3.0) * I1) * F_invT);
  if (m.c01_Pa != 0.0) {
    const T j43 = j23 * j23;
    P += (T(m.c01_Pa) * j43) * (T(2.0) * (I1 * F - F * C) - (T(4.0 / 3.0) * I2) * F_invT);
  }
  return P;
}

// Cauchy stress of the full (pointwise) W, written independently of the
// functions above through the isochoric left Cauchy-Green tensor Bb:
//   sigma = 2/J dev[(C10 + C01 I1b) Bb - C01 Bb^2] + K (J-1) I.
// Used by the closed-form tests and for output.
Eigen::Matrix3d CauchyStress(const HyperelasticMaterial& m, const Eigen::Matrix3d& F);

double VonMises_Pa(const Eigen::Matrix3d& sigma);

}  // namespace simchair
