// The reference 15-node wedge (segment_wedge_mesh.h; VTK_QUADRATIC_WEDGE,
// CalculiX C3D15): serendipity shape functions on (xi, eta) in the unit
// triangle times zeta in [-1, 1], and an 18-point product rule (Dunavant's
// 6-point degree-4 triangle rule x 3-point Gauss-Legendre), shared by the mesh
// (its volume) and the 3-D element (fe/solid_element.h). With
// lambda = (1 - xi - eta, xi, eta):
//   corner i at zeta = -/+1:  lambda_i (2 lambda_i - 1)(1 -/+ zeta)/2 - lambda_i (1 - zeta^2)/2
//   mid-side ij at zeta -/+1: 2 lambda_i lambda_j (1 -/+ zeta)
//   vertical mid-side i:      lambda_i (1 - zeta^2)
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace simchair {

inline constexpr int kWedge15Nodes = 15;
inline constexpr int kWedge15GaussPoints = 18;

using Wedge15Shape = Eigen::Matrix<double, 15, 1>;
using Wedge15ShapeDerivatives = Eigen::Matrix<double, 15, 3>;   // d N_a / d (xi, eta, zeta)

inline void Wedge15ShapeFunctions(double xi, double eta, double zeta, Wedge15Shape* N, Wedge15ShapeDerivatives* dN) {
  const std::array<double, 3> l = {1.0 - xi - eta, xi, eta};
  const std::array<std::array<double, 2>, 3> dl = {{{-1.0, -1.0}, {1.0, 0.0}, {0.0, 1.0}}};  // d lambda / d (xi, eta)
  const std::array<std::array<int, 2>, 3> edge = {{{0, 1}, {1, 2}, {2, 0}}};
  const double b = 1.0 - zeta * zeta;
  for (int side = 0; side < 2; ++side) {
    const double sz = side == 0 ? -1.0 : 1.0, f = 1.0 + sz * zeta;  // (1 -/+ zeta)
    for (int i = 0; i < 3; ++i) {
      const int a = 3 * side + i;
      (*N)(a) = 0.5 * l[i] * (2.0 * l[i] - 1.0) * f - 0.5 * l[i] * b;
      const double dNdl = 0.5 * (4.0 * l[i] - 1.0) * f - 0.5 * b;
      for (int k = 0; k < 2; ++k) (*dN)(a, k) = dNdl * dl[i][k];
      (*dN)(a, 2) = 0.5 * l[i] * (2.0 * l[i] - 1.0) * sz + l[i] * zeta;
      const int m = 6 + 3 * side + i, p = edge[i][0], q = edge[i][1];
      (*N)(m) = 2.0 * l[p] * l[q] * f;
      for (int k = 0; k < 2; ++k) (*dN)(m, k) = 2.0 * (dl[p][k] * l[q] + l[p] * dl[q][k]) * f;
      (*dN)(m, 2) = 2.0 * l[p] * l[q] * sz;
    }
  }
  for (int i = 0; i < 3; ++i) {
    (*N)(12 + i) = l[i] * b;
    for (int k = 0; k < 2; ++k) (*dN)(12 + i, k) = dl[i][k] * b;
    (*dN)(12 + i, 2) = -2.0 * l[i] * zeta;
  }
}

struct WedgeGaussPoint {
  double xi, eta, zeta, weight;   // weights sum to 1 (= 1/2 x 2)
};

inline std::array<WedgeGaussPoint, kWedge15GaussPoints> Wedge15GaussRule() {
  constexpr double kA = 0.445948490915965, kWA = 0.223381589678011 / 2.0;
  constexpr double kB = 0.091576213509771, kWB = 0.109951743655322 / 2.0;
  const std::array<std::array<double, 3>, 6> tri = {{{kA, kA, kWA},
                                                     {1.0 - 2.0 * kA, kA, kWA},
                                                     {kA, 1.0 - 2.0 * kA, kWA},
                                                     {kB, kB, kWB},
                                                     {1.0 - 2.0 * kB, kB, kWB},
                                                     {kB, 1.0 - 2.0 * kB, kWB}}};
  const double g = std::sqrt(0.6);
  const std::array<std::array<double, 2>, 3> line = {{{-g, 5.0 / 9.0}, {0.0, 8.0 / 9.0}, {g, 5.0 / 9.0}}};
  std::array<WedgeGaussPoint, kWedge15GaussPoints> rule{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 3; ++j) rule[3 * i + j] = {tri[i][0], tri[i][1], line[j][0], tri[i][2] * line[j][1]};
  return rule;
}

}  // namespace simchair
