// 3-D contact with the rigid head (fe/rigid_head.h, fe/solid_contact.h): the
// capsule's signed distance (a sphere for length 0) against its closed form
// and its normal against central differences of it; the surface points'
// weights integrate the face area; the contact residual and tangent against
// central differences, frictionless, sticking and slipping (2-D slip in the
// tangent plane: |tau| = mu p along the trial direction).
#include "fe/solid_contact.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/finite_difference.h"

namespace simchair::solid_contact_test {
namespace {

using simchair::testing::CentralDifferenceGradient;
using simchair::testing::CentralDifferenceJacobian;
using simchair::testing::MatchesCentralDifferences;

RigidHead Capsule(double length) {
  RigidHead h;
  h.radius_m = 0.01;
  h.length_m = length;
  h.axis = Eigen::Vector3d::UnitZ();
  return h;
}

TEST(RigidHead, CapsuleAndSphereDistances) {
  const Eigen::Vector3d c(0.0, 0.02, 0.0);
  Eigen::Vector3d n;
  // Sphere: |x - c| - r.
  const Eigen::Vector3d x(0.003, 0.008, 0.004);
  EXPECT_NEAR(Capsule(0.0).SignedDistance<double>(x, c, &n), (x - c).norm() - 0.01, 1e-16);
  // Capsule of length 0.03: beside the straight part the distance to the axis,
  // beyond its end the distance to the end's centre.
  EXPECT_NEAR(Capsule(0.03).SignedDistance<double>(x, c, &n), std::hypot(0.003, 0.012) - 0.01, 1e-16);
  EXPECT_NEAR(n.z(), 0.0, 1e-16);
  const Eigen::Vector3d y(0.003, 0.008, 0.02);
  EXPECT_NEAR(Capsule(0.03).SignedDistance<double>(y, c, &n), (y - c - Eigen::Vector3d(0, 0, 0.015)).norm() - 0.01,
              1e-16);
  for (const Eigen::Vector3d& p : {x, y}) {
    const RigidHead h = Capsule(0.03);
    h.SignedDistance<double>(p, c, &n);
    const Eigen::VectorXd grad = CentralDifferenceGradient(
        [&](const Eigen::VectorXd& q) {
          Eigen::Vector3d m;
          return h.SignedDistance<double>(q, c, &m);
        },
        p, 1e-8);
    EXPECT_TRUE(MatchesCentralDifferences(n, grad, 1e-7));
  }
}

// One curved 8-node face under the head: a patch of the cylinder y = y(x)
// slightly bulged, in z from 0 to dz.
struct Face {
  std::vector<Eigen::Vector3d> nodes;
  std::array<int, 8> ids = {0, 1, 2, 3, 4, 5, 6, 7};
  Face() {
    const double x0 = -0.002, x1 = 0.003, z0 = 0.0, z1 = 0.004;
    const double r[8] = {-1, 1, 1, -1, 0, 1, 0, -1}, s[8] = {-1, -1, 1, 1, -1, 0, 1, 0};
    for (int a = 0; a < 8; ++a) {
      const double x = x0 + 0.5 * (r[a] + 1) * (x1 - x0), z = z0 + 0.5 * (s[a] + 1) * (z1 - z0);
      nodes.emplace_back(x, -2.0 * x * x, z);   // its outward normal +y
    }
  }
  Eigen::VectorXd Positions() const {
    Eigen::VectorXd v(24);
    for (int a = 0; a < 8; ++a) v.segment<3>(3 * a) = nodes[a];
    return v;
  }
};

TEST(SurfacePoints, WeightsIntegrateTheFaceArea) {
  Face f;
  for (auto& x : f.nodes) x.y() = 0.0;   // flat 5 mm x 4 mm
  const auto points = MakeSurfacePoints({f.ids}, f.nodes, Eigen::Vector3d::Zero());
  ASSERT_EQ(points.size(), 12u);
  double area = 0.0;
  for (const auto& p : points) {
    area += p.weight;
    double sum = 0.0;
    for (double N : p.N) sum += N;
    EXPECT_NEAR(sum, 1.0, 1e-15);
  }
  EXPECT_NEAR(area, 0.005 * 0.004, 1e-18);
}

// turn_rad: how far the head has turned about Z since the history's state.
void CheckTangent(double friction, double slip_m, bool expect_slip, double turn_rad = 0.0) {
  const Face f;
  RigidHead head = Capsule(0.006);
  head.radius_m = 0.05;
  const Eigen::Vector3d c_n(0.0, 0.05 + 2e-5, 0.0);               // head centre of the last converged state
  const Eigen::Vector3d c = c_n + Eigen::Vector3d(slip_m, -1.5e-4, 0.5 * slip_m);   // pressed and moved on
  ContactParameters par{1e12, 1e11, friction, 50.0};
  std::vector<SurfacePoint> points = MakeSurfacePoints({f.ids}, f.nodes, c_n);
  int slipping = 0, pressed = 0;
  double worst = 0.0;
  for (SurfacePoint& sp : points) {
    sp.tangential_traction_Pa = Eigen::Vector3d(1e3, 0.0, -2e3);   // a history not in the tangent plane
    sp.multiplier_Pa = 1e4;
    auto residual = [&](const Eigen::VectorXd& x) {
      Eigen::Matrix<double, 8, 3> xf;
      for (int a = 0; a < 8; ++a) xf.row(a) = x.segment<3>(3 * a).transpose();
      Eigen::Matrix<double, 24, 1> r;
      SurfacePointResidualAndTangent(sp, head, {c, turn_rad}, par, xf, &r, nullptr, nullptr);
      return Eigen::VectorXd(r);
    };
    const Eigen::VectorXd x = f.Positions();
    Eigen::Matrix<double, 8, 3> xf;
    for (int a = 0; a < 8; ++a) xf.row(a) = x.segment<3>(3 * a).transpose();
    Eigen::Matrix<double, 24, 1> r;
    Eigen::Matrix<double, 24, 24> K;
    SurfacePointState st;
    SurfacePointResidualAndTangent(sp, head, {c, turn_rad}, par, xf, &r, &K, &st);
    if (st.pressure_Pa <= 1e3) continue;
    ++pressed;
    slipping += st.slipping;
    const Eigen::MatrixXd K_fd = CentralDifferenceJacobian(residual, x, 1e-10);
    worst = std::max(worst, (K - K_fd).norm() / K.norm());
    EXPECT_TRUE(MatchesCentralDifferences(K, K_fd, 1e-6));
    if (st.slipping) {
      EXPECT_NEAR(st.tangential_traction_Pa.norm(), friction * st.pressure_Pa, 1e-9 * st.pressure_Pa);
    }
    // Traction = p n + tau with tau in the tangent plane.
    Eigen::Vector3d n;
    head.SignedDistance<double>(st.position_m, c, &n);
    EXPECT_NEAR(st.tangential_traction_Pa.dot(n), 0.0, 1e-9 * st.pressure_Pa);
    EXPECT_LT((st.traction_Pa - st.pressure_Pa * n - st.tangential_traction_Pa).norm(), 1e-9 * st.pressure_Pa);
  }
  std::printf("    mu %.1f: %d points pressed, %d slipping, max |K - K_fd| / |K| = %.2g\n", friction, pressed, slipping,
              worst);
  EXPECT_GT(pressed, 3);
  if (friction > 0.0) {
    EXPECT_EQ(slipping > 0, expect_slip);
  }
}

TEST(SurfaceContact, FrictionlessTangentMatchesCentralDifferences) { CheckTangent(0.0, 0.0, false); }
TEST(SurfaceContact, StickTangentMatchesCentralDifferences) { CheckTangent(0.5, 1e-9, false); }
TEST(SurfaceContact, SlipTangentMatchesCentralDifferences) { CheckTangent(0.3, 2e-4, true); }
// The head turned about Z (the grip about A): 1e-8 rad at 50 mm sticks, 0.01
// rad (0.5 mm at the surface) slips without the centre moving sideways.
TEST(SurfaceContact, TurnedHeadStickTangentMatchesCentralDifferences) { CheckTangent(0.5, 1e-9, false, 1e-8); }
TEST(SurfaceContact, TurnedHeadSlipTangentMatchesCentralDifferences) { CheckTangent(0.3, 0.0, true, 0.01); }

}  // namespace
}  // namespace simchair::solid_contact_test
