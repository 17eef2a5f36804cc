// Total-Lagrangian 6-node triangle for large-strain, nearly incompressible
// rubber, plane strain and axisymmetric on one code path (paper: the 2-D FE
// models of the hold-down insert, Fig. 8, and the guide-ring cushion, Fig. 14).
//
// Locking remedy: the mean-dilatation (P2/P0 mixed) formulation of Simo, Taylor
// and Pister (1985). The isochoric energy is integrated at the Gauss points with
// the pointwise F; the volumetric energy uses one dilatation per element,
//   theta_e = v_e / V_e = (1/V_e) \int J dV,   Pi_e = \int W_iso(F) dV + V_e U(theta_e),
// i.e. a constant pressure p_e = U'(theta_e) per element, condensed statically.
// Quadratic displacement / constant pressure triangles satisfy the inf-sup
// condition (unlike P1/P0), so the element neither locks nor shows pressure
// checkerboards. The 6-point degree-4 rule integrates the isochoric part: the
// 3-point rule leaves only 7 independent constraints for 9 deformation modes
// (spurious zero-energy modes with a condensed pressure).
//
// Axisymmetric: coordinates (r, z) = (x, y), dV = 2 pi r dA (whole ring), and
// F_33 = 1 + u_r / r (hoop stretch). Plane strain: dV = dA (per metre), F_33 = 1.
//
// Internal force f_a,i = sum_g w_g [P_iJ dN_a/dX_J + (axisym, i = r) P_33 N_a / R]
// with P = P_iso(F) + U'(theta_e) cof(F). It is the exact gradient of Pi_e; the
// tangent is its exact derivative (forward-mode automatic differentiation,
// ceres::Jet: in the 12 displacements for T6ForceAndTangent; for the
// two-field element the solver uses, in the planar F's 4 or 5 components,
// then K = sum_g w_g B^T (dP/dF) B), so Newton's method converges quadratically.
#pragma once

#include <Eigen/Core>
#include <array>

#include "fe/hyperelastic_material.h"

namespace simchair {

enum class PlanarKinematics { kPlaneStrain, kAxisymmetric };

inline constexpr int kT6Nodes = 6;
inline constexpr int kT6Dofs = 12;
inline constexpr int kT6GaussPoints = 6;
using T6Coordinates = Eigen::Matrix<double, 6, 2>;   // node rows: corners 0 1 2, mid-sides 01 12 20
using T6Vector = Eigen::Matrix<double, 12, 1>;       // (u_x, u_y) per node
using T6Matrix = Eigen::Matrix<double, 12, 12>;

// Shape functions and their derivatives at (xi, eta) of the reference triangle.
void T6ShapeFunctions(double xi, double eta, Eigen::Matrix<double, 6, 1>* N, Eigen::Matrix<double, 6, 2>* dN_dxi);

// What the element needs of its reference geometry, computed once.
struct T6ReferenceData {
  std::array<Eigen::Matrix<double, 6, 1>, kT6GaussPoints> N;
  std::array<Eigen::Matrix<double, 6, 2>, kT6GaussPoints> dN_dX;
  std::array<double, kT6GaussPoints> weight;   // w_g det(J0) (2 pi R for axisym) = dV
  std::array<double, kT6GaussPoints> radius;   // R at the point (axisym)
  double volume = 0.0;                         // V_e (m^2 per metre, or m^3)
  PlanarKinematics kinematics = PlanarKinematics::kPlaneStrain;
  // false: the volumetric term at every Gauss point with its own J (the plain
  // displacement element, which locks; kept only to demonstrate locking).
  bool mean_dilatation = true;
};

// Throws SolverError-free: returns false for an inverted or degenerate element.
bool MakeT6ReferenceData(const T6Coordinates& X, PlanarKinematics kinematics, T6ReferenceData* data);

// Deformation gradient at Gauss point g (3x3, out-of-plane F_33).
template <typename T>
Eigen::Matrix<T, 3, 3> T6DeformationGradient(const T6ReferenceData& d, int g, const Eigen::Matrix<T, 12, 1>& u) {
  Eigen::Matrix<T, 3, 3> F = Eigen::Matrix<T, 3, 3>::Identity();
  for (int a = 0; a < kT6Nodes; ++a)
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J) F(i, J) += u(2 * a + i) * d.dN_dX[g](a, J);
  if (d.kinematics == PlanarKinematics::kAxisymmetric) {
    T ur = T(0.0);
    for (int a = 0; a < kT6Nodes; ++a) ur += d.N[g](a) * u(2 * a);
    F(2, 2) += ur / d.radius[g];
  }
  return F;
}

// f_a,i += w_g [P_iJ dN_a/dX_J + (axisym, i = r) P_33 N_a / R] at Gauss point g.
template <typename T>
void AddT6GaussPointForce(const T6ReferenceData& d, int g, const Eigen::Matrix<T, 3, 3>& P,
                          Eigen::Matrix<T, 12, 1>* f) {
  const T w = T(d.weight[g]);
  for (int a = 0; a < kT6Nodes; ++a) {
    for (int i = 0; i < 2; ++i) {
      T s = P(i, 0) * d.dN_dX[g](a, 0) + P(i, 1) * d.dN_dX[g](a, 1);
      if (i == 0 && d.kinematics == PlanarKinematics::kAxisymmetric) s += P(2, 2) * (d.N[g](a) / d.radius[g]);
      (*f)(2 * a + i) += w * s;
    }
  }
}

// Element internal force (templated for the automatic tangent). Returns false
// when some J <= 0 (the caller treats the state as inadmissible).
template <typename T>
bool T6InternalForce(const T6ReferenceData& d, const HyperelasticMaterial& m, const Eigen::Matrix<T, 12, 1>& u,
                     Eigen::Matrix<T, 12, 1>* f) {
  std::array<Eigen::Matrix<T, 3, 3>, kT6GaussPoints> F;
  T v = T(0.0);
  for (int g = 0; g < kT6GaussPoints; ++g) {
    F[g] = T6DeformationGradient(d, g, u);
    const T J = Determinant3(F[g]);
    if (!(J > T(0.0))) return false;
    v += T(d.weight[g]) * J;
  }
  const T p_e = VolumetricStress(m, v / T(d.volume));  // U'(theta_e)
  f->setZero();
  for (int g = 0; g < kT6GaussPoints; ++g) {
    const T p_g = d.mean_dilatation ? p_e : VolumetricStress(m, Determinant3(F[g]));
    const Eigen::Matrix<T, 3, 3> P = IsochoricFirstPiola(m, F[g]) + p_g * Cofactor3(F[g]);
    AddT6GaussPointForce(d, g, P, f);
  }
  return true;
}

// The same element in its two-field (u, p) form with the element pressure
// p_e an unknown of the Newton iteration (Simo, Taylor and Pister 1985, before
// static condensation):
//   Pi_e(u, p) = sum_g w_g W_iso(F_g) + p (v_e(u) - V_e) - V_e p^2 / (2 K),
//   f_u = dPi_e/du = f_iso + p g,  g = dv_e/du,   r_p = dPi_e/dp = v_e - V_e - V_e p / K.
// Its stationary point is the mean-dilatation element's (p = K (theta_e - 1));
// Newton on (u, p) differs in the iterates: the pressure follows the
// linearised volume change instead of K times the true one, so a step that
// changes an element's volume at second order does not make a pressure spike
// of order K (bulk modulus / shear modulus ~ 700 for the reference rubbers)
// that the line search would have to cut. Returns false when some J <= 0.
template <typename T>
bool T6MixedInternalForce(const T6ReferenceData& d, const HyperelasticMaterial& m, const Eigen::Matrix<T, 12, 1>& u,
                          double p_Pa, Eigen::Matrix<T, 12, 1>* f, T* v) {
  *v = T(0.0);
  f->setZero();
  for (int g = 0; g < kT6GaussPoints; ++g) {
    const Eigen::Matrix<T, 3, 3> F = T6DeformationGradient(d, g, u);
    const T J = Determinant3(F);
    if (!(J > T(0.0))) return false;
    *v += T(d.weight[g]) * J;
    const Eigen::Matrix<T, 3, 3> P = IsochoricFirstPiola(m, F) + T(p_Pa) * Cofactor3(F);
    AddT6GaussPointForce(d, g, P, f);
  }
  return true;
}

// f_u and v_e of the two-field element with their exact derivatives:
// K_uu = df_u/du (including p dg/du) and g = dv_e/du. False when inverted.
struct T6MixedTangent {
  T6Vector f_u;
  T6Matrix K_uu;
  T6Vector g;          // dv_e/du; also df_u/dp
  double volume = 0;   // v_e
};
bool T6MixedForceAndTangent(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u, double p_Pa,
                            T6MixedTangent* t);

// Pi_e = sum_g w_g W_iso(F_g) + V_e U(theta_e). For tests (f = dPi_e/du).
double T6StrainEnergy(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u);

// Internal force and its exact tangent d f / d u. False when inverted.
bool T6ForceAndTangent(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u, T6Vector* f,
                       T6Matrix* K);

struct T6StressResult {
  double von_mises_Pa = 0.0;   // mean over the Gauss points
  double pressure_Pa = 0.0;    // -tr(sigma)/3, mean
  double dilatation = 1.0;     // theta_e
};
T6StressResult T6Stresses(const T6ReferenceData& d, const HyperelasticMaterial& m, const T6Vector& u);

}  // namespace simchair
