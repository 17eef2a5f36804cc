#include "fe/large_strain_element.h"

#include <ceres/jet.h>

#include <cmath>
#include <numbers>

namespace simchair {
namespace {

// Dunavant's 6-point rule, degree 4, on the reference triangle (weights sum to 1/2).
struct GaussPoint {
  double xi, eta, w;
};
constexpr double kA = 0.445948490915965, kWA = 0.223381589678011 / 2.0;
constexpr double kB = 0.091576213509771, kWB = 0.109951743655322 / 2.0;
constexpr std::array<GaussPoint, kT6GaussPoints> kRule = {{{kA, kA, kWA},
                                                           {1.0 - 2.0 * kA, kA, kWA},
                                                           {kA, 1.0 - 2.0 * kA, kWA},
                                                           {kB, kB, kWB},
                                                           {1.0 - 2.0 * kB, kB, kWB},
                                                           {kB, 1.0 - 2.0 * kB, kWB}}};

}  // namespace

void T6ShapeFunctions(double xi, double eta, Eigen::Matrix<double, 6, 1>* N, Eigen::Matrix<double, 6, 2>* dN) {
  const double L = 1.0 - xi - eta;
  (*N) << L * (2.0 * L - 1.0), xi * (2.0 * xi - 1.0), eta * (2.0 * eta - 1.0), 4.0 * L * xi, 4.0 * xi * eta,
      4.0 * eta * L;
  (*dN) << -(4.0 * L - 1.0), -(4.0 * L - 1.0),  //
      4.0 * xi - 1.0, 0.0,                      //
      0.0, 4.0 * eta - 1.0,                     //
      4.0 * (L - xi), -4.0 * xi,                //
      4.0 * eta, 4.0 * xi,                      //
      -4.0 * eta, 4.0 * (L - eta);
}

bool MakeT6ReferenceData(const T6Coordinates& X, PlanarKinematics kinematics, T6ReferenceData* d) {
  d->kinematics = kinematics;
  d->volume = 0.0;
  for (int g = 0; g < kT6GaussPoints; ++g) {
    Eigen::Matrix<double, 6, 2> dN_dxi;
    T6ShapeFunctions(kRule[g].xi, kRule[g].eta, &d->N[g], &dN_dxi);
    const Eigen::Matrix2d J0 = X.transpose() * dN_dxi;  // dX_i / dxi_j
    const double det = J0.determinant();
    if (!(det > 0.0)) return false;
    d->dN_dX[g] = dN_dxi * J0.inverse();
    d->radius[g] = d->N[g].dot(X.col(0));
    double w = kRule[g].w * det;
    if (kinematics == PlanarKinematics::kAxisymmetric) {
      if (!(d->radius[g] > 0.0)) return false;
      w *= 2.0 * std::numbers::pi * d->radius[g];
    }
    d->weight[g] = w;
    d->volume += w;
  }
  return true;
}

double T6StrainEnergy(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u) {
  double energy = 0.0, v = 0.0;
  for (int g = 0; g < kT6GaussPoints; ++g) {
    const Eigen::Matrix3d F = T6DeformationGradient<double>(d, g, u);
    energy += d.weight[g] * IsochoricStrainEnergy(m, F);
    v += d.weight[g] * Determinant3(F);
  }
  if (!d.mean_dilatation) {
    for (int g = 0; g < kT6GaussPoints; ++g) {
      const double J = Determinant3<double>(T6DeformationGradient<double>(d, g, u));
      energy += d.weight[g] * 0.5 * m.bulk_modulus_Pa * (J - 1.0) * (J - 1.0);
    }
    return energy;
  }
  const double theta = v / d.volume;
  return energy + d.volume * 0.5 * m.bulk_modulus_Pa * (theta - 1.0) * (theta - 1.0);
}

bool T6ForceAndTangent(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u, T6Vector* f,
                       T6Matrix* K) {
  using Jet = ceres::Jet<double, kT6Dofs>;
  Eigen::Matrix<Jet, 12, 1> uj;
  for (int i = 0; i < kT6Dofs; ++i) uj(i) = Jet(u(i), i);
  Eigen::Matrix<Jet, 12, 1> fj;
  if (!T6InternalForce(d, m, uj, &fj)) return false;
  for (int i = 0; i < kT6Dofs; ++i) {
    (*f)(i) = fj(i).a;
    if (K) K->row(i) = fj(i).v.transpose();
  }
  return true;
}

namespace {

// The deformation-gradient components a planar element has (F_13 = F_31 =
// F_23 = F_32 = 0): F_11, F_12, F_21, F_22 and, axisymmetric, F_33 (plane
// strain: F_33 = 1, not a variable).
constexpr std::array<std::array<int, 2>, 5> kPlanarFIndex = {{{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 2}}};

// dF_alpha/du at Gauss point g, the NF components above by the element's 12
// displacements: F_iJ = delta_iJ + sum_a u_a,i dN_a/dX_J and, axisymmetric,
// F_33 = 1 + sum_a N_a u_a,r / R.
template <int NF>
Eigen::Matrix<double, NF, kT6Dofs> PlanarFGradient(const T6ReferenceData& d, int g) {
  Eigen::Matrix<double, NF, kT6Dofs> B = Eigen::Matrix<double, NF, kT6Dofs>::Zero();
  for (int a = 0; a < kT6Nodes; ++a) {
    for (int alpha = 0; alpha < 4; ++alpha) B(alpha, 2 * a + kPlanarFIndex[alpha][0]) = d.dN_dX[g](a, kPlanarFIndex[alpha][1]);
    if constexpr (NF == 5) B(4, 2 * a) = d.N[g](a) / d.radius[g];
  }
  return B;
}

// The chain rule through F instead of automatic differentiation in all 12
// displacements: the material's P(F) = P_iso(F) + p cof(F) and its
// derivative A = dP/dF in closed form (FirstPiolaAndDerivative) in the NF
// components of a planar F, then, with B = dF/du (PlanarFGradient),
//   f_u = sum_g w_g B^T P,  K_uu = sum_g w_g B^T A B,  g = sum_g w_g B^T cof(F),
// the same exact derivative as differentiating T6MixedInternalForce in u
// (tests/fe/large_strain_element_test.cpp checks both). The element kernels
// were a third of the rubber stage with ceres::Jet<12> through the element,
// a fifth with Jet<NF> through P(F).
template <int NF>
bool MixedForceAndTangentThroughF(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u,
                                  double p_Pa, T6MixedTangent* t) {
  static constexpr std::array<std::array<int, 2>, NF> components = [] {
    std::array<std::array<int, 2>, NF> c{};
    for (int a = 0; a < NF; ++a) c[a] = kPlanarFIndex[a];
    return c;
  }();
  t->f_u.setZero();
  t->K_uu.setZero();
  t->g.setZero();
  t->volume = 0.0;
  for (int g = 0; g < kT6GaussPoints; ++g) {
    const Eigen::Matrix3d F = T6DeformationGradient(d, g, u);
    Eigen::Matrix<double, NF, 1> P_alpha;
    Eigen::Matrix<double, NF, NF> A;
    if (!FirstPiolaAndDerivative<NF>(m, F, p_Pa, components, &P_alpha, &A)) return false;
    const Eigen::Matrix3d cof = Cofactor3(F);
    Eigen::Matrix<double, NF, 1> cof_alpha;
    for (int alpha = 0; alpha < NF; ++alpha) cof_alpha(alpha) = cof(kPlanarFIndex[alpha][0], kPlanarFIndex[alpha][1]);
    const double w = d.weight[g];
    // B's column 2a+i has its entries in the rows alpha with kPlanarFIndex[alpha][0] = i
    // (dN_a/dX_J) and, axisymmetric, row 4 for i = 0 (N_a / R): products over
    // those alone, a third of the dense ones.
    const Eigen::Matrix<double, NF, kT6Dofs> B = PlanarFGradient<NF>(d, g);
    const Eigen::Matrix<double, NF, NF> wA = w * A;
    Eigen::Matrix<double, NF, kT6Dofs> wAB;
    for (int c = 0; c < kT6Dofs; ++c) {
      const int i = c % 2;
      wAB.col(c) = wA.col(2 * i) * B(2 * i, c) + wA.col(2 * i + 1) * B(2 * i + 1, c);
      if constexpr (NF == 5) if (i == 0) wAB.col(c) += wA.col(4) * B(4, c);
    }
    for (int r = 0; r < kT6Dofs; ++r) {
      const int i = r % 2;
      Eigen::Matrix<double, 1, kT6Dofs> row = B(2 * i, r) * wAB.row(2 * i) + B(2 * i + 1, r) * wAB.row(2 * i + 1);
      if constexpr (NF == 5) if (i == 0) row += B(4, r) * wAB.row(4);
      t->K_uu.row(r) += row;
    }
    t->f_u.noalias() += B.transpose().lazyProduct(w * P_alpha);
    t->g.noalias() += B.transpose().lazyProduct(w * cof_alpha);
    t->volume += w * Determinant3(F);
  }
  return true;
}

}  // namespace

bool T6MixedForceAndTangent(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u, double p_Pa,
                            T6MixedTangent* t) {
  if (d.kinematics == PlanarKinematics::kAxisymmetric) return MixedForceAndTangentThroughF<5>(d, m, u, p_Pa, t);
  return MixedForceAndTangentThroughF<4>(d, m, u, p_Pa, t);
}

T6StressResult T6Stresses(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u) {
  std::array<Eigen::Matrix3d, kT6GaussPoints> F;
  double v = 0.0;
  for (int g = 0; g < kT6GaussPoints; ++g) {
    F[g] = T6DeformationGradient<double>(d, g, u);
    v += d.weight[g] * F[g].determinant();
  }
  T6StressResult r;
  r.dilatation = v / d.volume;
  const double p_e = VolumetricStress(m, r.dilatation);
  double vm = 0.0, pr = 0.0;
  for (int g = 0; g < kT6GaussPoints; ++g) {
    const double J = F[g].determinant();
    const double p_g = d.mean_dilatation ? p_e : VolumetricStress(m, J);
    const Eigen::Matrix3d P = IsochoricFirstPiola<double>(m, F[g]) + p_g * Cofactor3<double>(F[g]);
    const Eigen::Matrix3d sigma = P * F[g].transpose() / J;
    vm += d.weight[g] * VonMises_Pa(sigma);
    pr += d.weight[g] * (-sigma.trace() / 3.0);
  }
  r.von_mises_Pa = vm / d.volume;
  r.pressure_Pa = pr / d.volume;
  return r;
}

}  // namespace simchair
