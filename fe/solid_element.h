// Total-Lagrangian 15-node wedge (meshes/wedge15_shape_functions.h) for
// large-strain, nearly incompressible rubber in 3-D: the hold-down insert's
// segment (paper: "hyperelastic material behavior, large displacements/strains
// as well as 3-D friction contact", Fig. 8). The 2-D T6's formulation
// (large_strain_element.h) in 3-D:
//
// mean dilatation (P2/P0, Simo, Taylor and Pister 1985), one dilatation per element,
//   theta_e = v_e / V_e = (1/V_e) \int J dV,   Pi_e = \int W_iso(F) dV + V_e U(theta_e),
// f_a,i = sum_g w_g P_iJ dN_a/dX_J,  P = P_iso(F) + p cof(F),  p = U'(theta_e);
// or its two-field (u, p) form with p_e an unknown (T6MixedInternalForce's):
//   f_u = f_iso + p g,  g = dv_e/du = sum_g w_g cof(F) : dN.
// The 18-point rule integrates the isochoric part (the 6-point triangle rule
// for the reason the T6 uses it, x 3 Gauss points along the sweep).
//
// Tangent: K_ab = sum_g w_g dN_a/dX_J A_iJkL dN_b/dX_L (+ K/V_e g g^T condensed),
// A = dP/dF at fixed p the exact derivative by ceres::Jet over the 9
// components of F (9 partials per Gauss point instead of 45 per element).
#pragma once

#include <Eigen/Core>
#include <array>

#include "fe/hyperelastic_material.h"
#include "meshes/wedge15_shape_functions.h"

namespace simchair {

inline constexpr int kWedge15Dofs = 45;
using Wedge15Coordinates = Eigen::Matrix<double, 15, 3>;   // node rows, VTK_QUADRATIC_WEDGE order
using Wedge15Vector = Eigen::Matrix<double, 45, 1>;        // (u_x, u_y, u_z) per node
using Wedge15Matrix = Eigen::Matrix<double, 45, 45>;

struct Wedge15ReferenceData {
  std::array<Eigen::Matrix<double, 15, 3>, kWedge15GaussPoints> dN_dX;
  std::array<double, kWedge15GaussPoints> weight;   // w_g det(J0) = dV
  double volume = 0.0;                              // V_e
  // false: the volumetric term at every Gauss point with its own J (the plain
  // displacement element, which locks; for the tests only).
  bool mean_dilatation = true;
};

// False for an inverted or degenerate element.
bool MakeWedge15ReferenceData(const Wedge15Coordinates& X, Wedge15ReferenceData* data);

inline Eigen::Matrix3d Wedge15DeformationGradient(const Wedge15ReferenceData& d, int g, const Wedge15Vector& u) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 15>> U(u.data());
  return Eigen::Matrix3d::Identity() + U * d.dN_dX[g];
}

// Internal force at pressure `pressure_Pa` (two-field) or, null, at the
// condensed p_e = U'(theta_e). `volume`: v_e. False: some J <= 0.
bool Wedge15InternalForce(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const Wedge15Vector& u,
                          const double* pressure_Pa, Wedge15Vector* f, double* volume = nullptr);

// f_u, K_uu (at fixed p), g = dv_e/du and v_e. With pressure_Pa null the
// condensed element: p = U'(theta_e) and K = K_uu + (K / V_e) g g^T, its exact
// tangent. False when inverted.
struct Wedge15Tangent {
  Wedge15Vector f;
  Wedge15Matrix K;
  Wedge15Vector g;
  double volume = 0.0;
};
bool Wedge15ForceAndTangent(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const Wedge15Vector& u,
                            const double* pressure_Pa, Wedge15Tangent* t);

// Pi_e = sum_g w_g W_iso(F_g) + V_e U(theta_e) (f = dPi_e/du; for the tests).
double Wedge15StrainEnergy(const Wedge15ReferenceData& d, const HyperelasticMaterial& m, const Wedge15Vector& u);

struct Wedge15StressResult {
  double von_mises_Pa = 0.0;   // mean over the Gauss points
  double pressure_Pa = 0.0;    // -tr(sigma)/3, mean
  double dilatation = 1.0;     // theta_e
};
Wedge15StressResult Wedge15Stresses(const Wedge15ReferenceData& d, const HyperelasticMaterial& m,
                                    const Wedge15Vector& u);

}  // namespace simchair
