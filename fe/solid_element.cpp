#include "fe/solid_element.h"


#include <Eigen/LU>
#include <array>
#include <cmath>

namespace simchair {
namespace {

// The Gauss points' F, J and v_e = sum w J; false when some J <= 0.
bool Kinematics(const Wedge15ReferenceData& d, const Wedge15Vector& u,
                std::array<Eigen::Matrix3d, kWedge15GaussPoints>* F, double* v) {
  *v = 0.0;
  for (int g = 0; g < kWedge15GaussPoints; ++g) {
    (*F)[g] = Wedge15DeformationGradient(d, g, u);
    const double J = (*F)[g].determinant();
    if (!(J > 0.0)) return false;
    *v += d.weight[g] * J;
  }
  return true;
}

// p at Gauss point g: the given two-field pressure, the condensed U'(theta_e),
// or (plain displacement element) U'(J_g).
double PressureAt(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const double* pressure_Pa,
                  double v, const Eigen::Matrix3d& F) {
  if (pressure_Pa) return *pressure_Pa;
  if (d.mean_dilatation) return VolumetricStress(m, v / d.volume);
  return VolumetricStress(m, F.determinant());
}

// f_a,i += w P_iJ dN_a/dX_J.
void AddForce(const Eigen::Matrix<double, 15, 3>& dN_dX, double w, const Eigen::Matrix3d& P, Wedge15Vector* f) {
  Eigen::Map<Eigen::Matrix<double, 3, 15>> F(f->data());
  F.noalias() += w * P * dN_dX.transpose();
}

// A = dP/dF at fixed p (rows: P_iJ, columns: F_kL, column-major index i + 3 J),
// in closed form (FirstPiolaAndDerivative, as the planar elements); the
// callers have checked det F > 0.
Eigen::Matrix<double, 9, 9> MaterialTangent(const HyperelasticMaterial& m, const Eigen::Matrix3d& F, double p,
                                            Eigen::Matrix3d* P) {
  static constexpr std::array<std::array<int, 2>, 9> kColumnMajor = {
      {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}}};
  Eigen::Matrix<double, 9, 1> P_k;
  Eigen::Matrix<double, 9, 9> A;
  if (!FirstPiolaAndDerivative<9>(m, F, p, kColumnMajor, &P_k, &A)) A.setConstant(std::nan(""));
  *P = Eigen::Map<const Eigen::Matrix3d>(P_k.data());
  return A;
}

// K += B^T A_w B with B = dF/du, F_kL += u_bk dN_b/dX_L: B's column (b, k)
// has three entries, dN_b/dX_L in the rows k + 3 L, so
//   (A_w B)(:, (b,k)) = sum_L A_w(:, k + 3L) dN_b/dX_L,
//   K((a,i), (b,k)) = sum_J dN_a/dX_J (A_w B)(i + 3J, (b,k)),
// a third of the dense product's multiplications (which was 15 % of a 3-D run).
void AddMaterialStiffness(const Eigen::Matrix<double, 15, 3>& dN_dX, const Eigen::Matrix<double, 9, 9>& A_w,
                          Wedge15Matrix* K) {
  Eigen::Matrix<double, 9, 45> AB;
  for (int b = 0; b < kWedge15Nodes; ++b)
    for (int k = 0; k < 3; ++k)
      AB.col(3 * b + k) = A_w.col(k) * dN_dX(b, 0) + A_w.col(k + 3) * dN_dX(b, 1) + A_w.col(k + 6) * dN_dX(b, 2);
  for (int a = 0; a < kWedge15Nodes; ++a)
    for (int i = 0; i < 3; ++i)
      K->row(3 * a + i) += dN_dX(a, 0) * AB.row(i) + dN_dX(a, 1) * AB.row(i + 3) + dN_dX(a, 2) * AB.row(i + 6);
}

}  // namespace

bool MakeWedge15ReferenceData(const Wedge15Coordinates& X, Wedge15ReferenceData* d) {
  const auto rule = Wedge15GaussRule();
  d->volume = 0.0;
  Wedge15Shape N;
  Wedge15ShapeDerivatives dN;
  for (int g = 0; g < kWedge15GaussPoints; ++g) {
    Wedge15ShapeFunctions(rule[g].xi, rule[g].eta, rule[g].zeta, &N, &dN);
    const Eigen::Matrix3d J0 = X.transpose() * dN;   // dX_i / dxi_j
    const double det = J0.determinant();
    if (!(det > 0.0)) return false;
    d->dN_dX[g] = dN * J0.inverse();
    d->weight[g] = rule[g].weight * det;
    d->volume += d->weight[g];
  }
  return true;
}

bool Wedge15InternalForce(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const Wedge15Vector& u,
                          const double* pressure_Pa, Wedge15Vector* f, double* volume) {
  std::array<Eigen::Matrix3d, kWedge15GaussPoints> F;
  double v = 0.0;
  if (!Kinematics(d, u, &F, &v)) return false;
  if (volume) *volume = v;
  f->setZero();
  for (int g = 0; g < kWedge15GaussPoints; ++g) {
    const double p = PressureAt(d, m, pressure_Pa, v, F[g]);
    AddForce(d.dN_dX[g], d.weight[g], IsochoricFirstPiola<double>(m, F[g]) + p * Cofactor3<double>(F[g]), f);
  }
  return true;
}

bool Wedge15ForceAndTangent(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const Wedge15Vector& u,
                            const double* pressure_Pa, Wedge15Tangent* t) {
  std::array<Eigen::Matrix3d, kWedge15GaussPoints> F;
  if (!Kinematics(d, u, &F, &t->volume)) return false;
  t->f.setZero();
  t->K.setZero();
  t->g.setZero();
  for (int g = 0; g < kWedge15GaussPoints; ++g) {
    const double w = d.weight[g];
    const double p = PressureAt(d, m, pressure_Pa, t->volume, F[g]);
    Eigen::Matrix3d P;
    const Eigen::Matrix<double, 9, 9> A = MaterialTangent(m, F[g], p, &P);
    AddForce(d.dN_dX[g], w, P, &t->f);
    AddForce(d.dN_dX[g], w, Cofactor3<double>(F[g]), &t->g);
    AddMaterialStiffness(d.dN_dX[g], w * A, &t->K);
    if (!pressure_Pa && !d.mean_dilatation) {
      // Plain element: p_g = K (J_g - 1) adds K w^2/w (cof:dN)(cof:dN)^T per point.
      Wedge15Vector gg = Wedge15Vector::Zero();
      AddForce(d.dN_dX[g], 1.0, Cofactor3<double>(F[g]), &gg);
      t->K.noalias() += w * m.bulk_modulus_Pa * gg * gg.transpose();
    }
  }
  if (!pressure_Pa && d.mean_dilatation) t->K.noalias() += (m.bulk_modulus_Pa / d.volume) * t->g * t->g.transpose();
  return true;
}

double Wedge15StrainEnergy(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const Wedge15Vector& u) {
  double energy = 0.0, v = 0.0;
  for (int g = 0; g < kWedge15GaussPoints; ++g) {
    const Eigen::Matrix3d F = Wedge15DeformationGradient(d, g, u);
    const double J = F.determinant();
    energy += d.weight[g] * IsochoricStrainEnergy(m, F);
    v += d.weight[g] * J;
    if (!d.mean_dilatation) energy += d.weight[g] * 0.5 * m.bulk_modulus_Pa * (J - 1.0) * (J - 1.0);
  }
  if (!d.mean_dilatation) return energy;
  const double theta = v / d.volume;
  return energy + d.volume * 0.5 * m.bulk_modulus_Pa * (theta - 1.0) * (theta - 1.0);
}

Wedge15StressResult Wedge15Stresses(const Wedge15ReferenceData& d, const HyperelasticMaterial& m,
                                    const Wedge15Vector& u) {
  std::array<Eigen::Matrix3d, kWedge15GaussPoints> F;
  Wedge15StressResult r;
  double v = 0.0;
  if (!Kinematics(d, u, &F, &v)) return r;
  r.dilatation = v / d.volume;
  double vm = 0.0, pr = 0.0;
  for (int g = 0; g < kWedge15GaussPoints; ++g) {
    const double J = F[g].determinant();
    const double p = PressureAt(d, m, nullptr, v, F[g]);
    const Eigen::Matrix3d P = IsochoricFirstPiola<double>(m, F[g]) + p * Cofactor3<double>(F[g]);
    const Eigen::Matrix3d sigma = P * F[g].transpose() / J;
    vm += d.weight[g] * VonMises_Pa(sigma);
    pr += d.weight[g] * (-sigma.trace() / 3.0);
  }
  r.von_mises_Pa = vm / d.volume;
  r.pressure_Pa = pr / d.volume;
  return r;
}

}  // namespace simchair
