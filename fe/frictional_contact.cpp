#include "fe/frictional_contact.h"

#include <cmath>
#include <numbers>

namespace simchair {

std::vector<ContactPoint> MakeContactPoints(const std::vector<std::array<int, 3>>& edges,
                                            const std::vector<Eigen::Vector2d>& nodes_m,
                                            PlanarKinematics kinematics, const Eigen::Vector2d& indenter_centre_m) {
  // 4-point Gauss-Legendre on s in [-1, 1]; edge nodes at s = -1, 0, +1.
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const std::array<double, 4> s = {-b, -a, a, b};
  const std::array<double, 4> w = {wb, wa, wa, wb};
  std::vector<ContactPoint> points;
  points.reserve(edges.size() * kContactPointsPerEdge);
  for (const auto& e : edges) {
    for (int k = 0; k < kContactPointsPerEdge; ++k) {
      ContactPoint cp;
      cp.nodes = e;
      cp.N = {0.5 * s[k] * (s[k] - 1.0), 1.0 - s[k] * s[k], 0.5 * s[k] * (s[k] + 1.0)};
      const std::array<double, 3> dN = {s[k] - 0.5, -2.0 * s[k], s[k] + 0.5};
      Eigen::Vector2d X = Eigen::Vector2d::Zero(), dX = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) {
        X += cp.N[i] * nodes_m[e[i]];
        dX += dN[i] * nodes_m[e[i]];
      }
      cp.weight = w[k] * dX.norm();
      if (kinematics == PlanarKinematics::kAxisymmetric) cp.weight *= 2.0 * std::numbers::pi * X.x();
      cp.position_m = X;
      cp.indenter_centre_m = indenter_centre_m;
      points.push_back(cp);
    }
  }
  return points;
}

void ContactPointResidualAndTangent(const ContactPoint& cp, const RigidIndenter& indenter,
                                    const IndenterPose& pose, const ContactParameters& par,
                                    const Eigen::Matrix<double, 3, 2>& x_edge, Eigen::Matrix<double, 6, 1>* r,
                                    Eigen::Matrix<double, 6, 6>* K, ContactPointState* state) {
  using Jet = ceres::Jet<double, 6>;
  Eigen::Matrix<Jet, 2, 1> x(Jet(0.0), Jet(0.0));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) x(j) += cp.N[i] * Jet(x_edge(i, j), 2 * i + j);
  const Eigen::Matrix<Jet, 2, 1> q = ContactTraction(cp, indenter, pose, par, x, state);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) {
      const Jet ri = -cp.weight * cp.N[i] * q(j);
      (*r)(2 * i + j) = ri.a;
      if (K) K->row(2 * i + j) = ri.v.transpose();
    }
  }
}

}  // namespace simchair
