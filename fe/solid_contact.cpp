#include "fe/solid_contact.h"

#include <Eigen/Geometry>
#include <cmath>

namespace simchair {

void Quad8ShapeFunctions(double r, double s, std::array<double, 8>* N, std::array<std::array<double, 2>, 8>* dN) {
  constexpr double kR[4] = {-1, 1, 1, -1}, kS[4] = {-1, -1, 1, 1};
  for (int a = 0; a < 4; ++a) {
    const double rr = kR[a] * r, ss = kS[a] * s;
    (*N)[a] = 0.25 * (1 + rr) * (1 + ss) * (rr + ss - 1);
    (*dN)[a] = {0.25 * kR[a] * (1 + ss) * (2 * rr + ss), 0.25 * kS[a] * (1 + rr) * (rr + 2 * ss)};
  }
  // Mid-sides 01 (s = -1), 12 (r = 1), 23 (s = 1), 30 (r = -1).
  (*N)[4] = 0.5 * (1 - r * r) * (1 - s), (*dN)[4] = {-r * (1 - s), -0.5 * (1 - r * r)};
  (*N)[5] = 0.5 * (1 + r) * (1 - s * s), (*dN)[5] = {0.5 * (1 - s * s), -s * (1 + r)};
  (*N)[6] = 0.5 * (1 - r * r) * (1 + s), (*dN)[6] = {-r * (1 + s), 0.5 * (1 - r * r)};
  (*N)[7] = 0.5 * (1 - r) * (1 - s * s), (*dN)[7] = {-0.5 * (1 - s * s), -s * (1 - r)};
}

std::vector<SurfacePoint> MakeSurfacePoints(const std::vector<std::array<int, 8>>& faces,
                                            const std::vector<Eigen::Vector3d>& nodes_m,
                                            const Eigen::Vector3d& head_centre_m) {
  // Along the face's r (a section edge of the swept surface) the 2-D
  // contact's 4-point Gauss-Legendre rule, along s (the sweep) 3 points.
  const double ga = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double gb = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double rs[4] = {-gb, -ga, ga, gb}, wr[4] = {wb, wa, wa, wb};
  const double g = std::sqrt(0.6);
  const double xs[3] = {-g, 0.0, g}, ws[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  std::vector<SurfacePoint> points;
  points.reserve(faces.size() * kSurfacePointsPerFace);
  std::array<std::array<double, 2>, 8> dN;
  for (const auto& f : faces) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j) {
        SurfacePoint sp;
        sp.nodes = f;
        Quad8ShapeFunctions(rs[i], xs[j], &sp.N, &dN);
        Eigen::Vector3d X = Eigen::Vector3d::Zero(), dr = X, ds = X;
        for (int a = 0; a < 8; ++a) {
          X += sp.N[a] * nodes_m[f[a]];
          dr += dN[a][0] * nodes_m[f[a]];
          ds += dN[a][1] * nodes_m[f[a]];
        }
        sp.weight = wr[i] * ws[j] * dr.cross(ds).norm();
        sp.position_m = X;
        sp.head_centre_m = head_centre_m;
        points.push_back(sp);
      }
  }
  return points;
}

void SurfacePointResidualAndTangent(const SurfacePoint& sp, const RigidHead& head, const HeadPose& pose,
                                    const ContactParameters& par, const Eigen::Matrix<double, 8, 3>& x_face,
                                    Eigen::Matrix<double, 24, 1>* r, Eigen::Matrix<double, 24, 24>* K,
                                    SurfacePointState* state) {
  using Jet = ceres::Jet<double, 24>;
  Eigen::Matrix<Jet, 3, 1> x(Jet(0.0), Jet(0.0), Jet(0.0));
  for (int a = 0; a < 8; ++a)
    for (int j = 0; j < 3; ++j) x(j) += sp.N[a] * Jet(x_face(a, j), 3 * a + j);
  const Eigen::Matrix<Jet, 3, 1> q = SurfaceTraction(sp, head, pose, par, x, state);
  for (int a = 0; a < 8; ++a)
    for (int j = 0; j < 3; ++j) {
      const Jet ri = -sp.weight * sp.N[a] * q(j);
      (*r)(3 * a + j) = ri.a;
      if (K) K->row(3 * a + j) = ri.v.transpose();
    }
}

}  // namespace simchair
