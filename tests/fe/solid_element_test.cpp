// The 3-D large-strain wedge (fe/solid_element.h): the patch test (a
// homogeneous deformation of a curved, distorted patch is reproduced to
// round-off, nearly incompressible, K/mu = 2000, with the stress of the
// closed form CauchyStress), force = gradient of the energy and the tangent =
// derivative of the force against central differences, condensed and
// two-field, and the plain displacement variant likewise.
#include "fe/solid_element.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "meshes/segment_wedge_mesh.h"
#include "tests/support/finite_difference.h"

namespace simchair::solid_element_test {
namespace {

using simchair::testing::CentralDifferenceGradient;
using simchair::testing::CentralDifferenceJacobian;
using simchair::testing::MatchesCentralDifferences;

const HyperelasticMaterial kRubber{0.4e6, 0.1e6, 2000.0 * 1.0e6};   // mu = 1 MPa, K = 2 GPa

WedgeMesh15 Patch() {
  MeshSizing s;
  s.element_size_m = 0.004;
  s.contact_element_size_m = 0.004;
  s.contact_radius_m = 1.0;
  TriangleMesh6 section = MeshRubberSection(RectangularInsertProfile(0.01, 0.008), s);
  SegmentSweep w;
  w.radius_m = 0.02;   // strongly curved: distorted wedges
  w.half_length_m = 0.012;
  w.layer_size_m = 0.005;
  w.contact_layer_size_m = 0.003;
  return SweepSection(section, w);
}

Wedge15Coordinates ElementX(const WedgeMesh15& mesh, int e) {
  Wedge15Coordinates X;
  for (int a = 0; a < 15; ++a) X.row(a) = mesh.nodes_m[mesh.wedges[e][a]].transpose();
  return X;
}

Eigen::Matrix3d HomogeneousF() {
  Eigen::Matrix3d F;
  F << 1.12, 0.07, -0.03, 0.02, 0.91, 0.05, -0.04, 0.06, 0.985;
  // Nearly isochoric (J = 1.0002: p = 0.4 MPa = 0.4 mu); a J of 1.004 would
  // be a hydrostatic tension of 8 mu, where the rubber is unstable (the
  // tangent indefinite, cavitation).
  return F * std::cbrt(1.0002 / F.determinant());
}

TEST(Wedge15Element, PatchTestReproducesAHomogeneousDeformationToRoundOff) {
  const WedgeMesh15 mesh = Patch();
  const int n = static_cast<int>(mesh.nodes_m.size());
  std::vector<Wedge15ReferenceData> data(mesh.wedges.size());
  for (size_t e = 0; e < mesh.wedges.size(); ++e) ASSERT_TRUE(MakeWedge15ReferenceData(ElementX(mesh, e), &data[e]));
  const Eigen::Matrix3d F0 = HomogeneousF();
  Eigen::VectorXd exact(3 * n);
  for (int a = 0; a < n; ++a) exact.segment<3>(3 * a) = (F0 - Eigen::Matrix3d::Identity()) * mesh.nodes_m[a];
  // Boundary nodes: those on a face.
  std::vector<bool> fixed(n, false);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < f.node_count; ++k) fixed[f.nodes[k]] = true;
  ASSERT_LT(std::count(fixed.begin(), fixed.end(), true), n);   // interior nodes exist
  // Start the interior 0.2 um off (larger random offsets change the volumes by 1 %: pressures of 20 mu, where rubber is unstable) and solve by Newton with the assembled tangent.
  Eigen::VectorXd u = exact;
  for (int a = 0; a < n; ++a)
    if (!fixed[a]) u.segment<3>(3 * a) += 2e-7 * Eigen::Vector3d(std::sin(a), std::cos(2.0 * a), std::sin(3.0 * a));
  for (int it = 0; it < 4; ++it) {   // quadratic: 2e-7 m, ~1e-12, round-off
    Eigen::VectorXd r = Eigen::VectorXd::Zero(3 * n);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (size_t e = 0; e < mesh.wedges.size(); ++e) {
      Wedge15Vector ue;
      for (int a = 0; a < 15; ++a) ue.segment<3>(3 * a) = u.segment<3>(3 * mesh.wedges[e][a]);
      Wedge15Tangent t;
      ASSERT_TRUE(Wedge15ForceAndTangent(data[e], kRubber, ue, nullptr, &t));
      for (int a = 0; a < 15; ++a) {
        r.segment<3>(3 * mesh.wedges[e][a]) += t.f.segment<3>(3 * a);
        for (int b = 0; b < 15; ++b)
          K.block<3, 3>(3 * mesh.wedges[e][a], 3 * mesh.wedges[e][b]) += t.K.block<3, 3>(3 * a, 3 * b);
      }
    }
    for (int a = 0; a < n; ++a)
      if (fixed[a]) {
        r.segment<3>(3 * a).setZero();
        K.middleRows<3>(3 * a).setZero();
        K.middleCols<3>(3 * a).setZero();
        K.block<3, 3>(3 * a, 3 * a).setIdentity();
      }
    u -= K.partialPivLu().solve(r);
  }
  const double error = (u - exact).cwiseAbs().maxCoeff();
  std::printf("    patch test: %zu wedges, %d nodes, max |u - u_exact| = %.3g m (|u| ~ %.3g m)\n", mesh.wedges.size(),
              n, error, exact.cwiseAbs().maxCoeff());
  EXPECT_LT(error, 1e-13);
  // Every element's stress is the closed form's.
  const Eigen::Matrix3d sigma = CauchyStress(kRubber, F0);
  for (size_t e = 0; e < mesh.wedges.size(); ++e) {
    Wedge15Vector ue;
    for (int a = 0; a < 15; ++a) ue.segment<3>(3 * a) = u.segment<3>(3 * mesh.wedges[e][a]);
    const Wedge15StressResult s = Wedge15Stresses(data[e], kRubber, ue);
    EXPECT_NEAR(s.von_mises_Pa, VonMises_Pa(sigma), 1e-9 * VonMises_Pa(sigma));
    EXPECT_NEAR(s.pressure_Pa, -sigma.trace() / 3.0, 1e-9 * std::abs(sigma.trace()));
    EXPECT_NEAR(s.dilatation, F0.determinant(), 1e-13);
  }
}

// One distorted element of the patch, deformed by a non-homogeneous field.
struct OneElement {
  Wedge15ReferenceData d;
  Wedge15Vector u;
  OneElement(bool mean_dilatation) {
    const WedgeMesh15 mesh = Patch();
    EXPECT_TRUE(MakeWedge15ReferenceData(ElementX(mesh, 3), &d));
    d.mean_dilatation = mean_dilatation;
    const Wedge15Coordinates X = ElementX(mesh, 3);
    for (int a = 0; a < 15; ++a) {
      const Eigen::Vector3d x = X.row(a).transpose();
      u.segment<3>(3 * a) = (HomogeneousF() - Eigen::Matrix3d::Identity()) * x +
                            2e-4 * Eigen::Vector3d(std::sin(1.3 * a), std::cos(0.7 * a), std::sin(2.1 * a + 1.0));
    }
  }
};

TEST(Wedge15Element, ForceIsTheGradientOfTheEnergyAndTheTangentItsDerivative) {
  for (bool md : {true, false}) {
    const OneElement el(md);
    auto force = [&](const Eigen::VectorXd& u) {
      Wedge15Vector f;
      EXPECT_TRUE(Wedge15InternalForce(el.d, kRubber, u, nullptr, &f));
      return Eigen::VectorXd(f);
    };
    auto energy = [&](const Eigen::VectorXd& u) { return Wedge15StrainEnergy(el.d, kRubber, u); };
    Wedge15Tangent t;
    ASSERT_TRUE(Wedge15ForceAndTangent(el.d, kRubber, el.u, nullptr, &t));
    const double h = 1e-8;   // of displacements ~ 1e-3 m
    const Eigen::MatrixXd K_fd = CentralDifferenceJacobian(force, el.u, h);
    const Eigen::VectorXd f_fd = CentralDifferenceGradient(energy, el.u, h);
    std::printf("    %s: |f - dPi/du| / |f| = %.2g, |K - df/du| / |K| = %.2g\n", md ? "mean dilatation" : "plain",
                (t.f - f_fd).norm() / t.f.norm(), (t.K - K_fd).norm() / t.K.norm());
    EXPECT_TRUE(MatchesCentralDifferences(t.f, f_fd, 1e-6));
    EXPECT_TRUE(MatchesCentralDifferences(t.K, K_fd, 1e-6));
    EXPECT_LT((t.f - force(el.u)).norm(), 1e-12 * t.f.norm());
    EXPECT_LT((t.K - t.K.transpose()).norm(), 1e-12 * t.K.norm());
  }
}

TEST(Wedge15Element, TwoFieldTangentAndVolumeGradient) {
  const OneElement el(true);
  const double p = 3.0e5;
  auto force = [&](const Eigen::VectorXd& u) {
    Wedge15Vector f;
    EXPECT_TRUE(Wedge15InternalForce(el.d, kRubber, u, &p, &f));
    return Eigen::VectorXd(f);
  };
  auto volume = [&](const Eigen::VectorXd& u) {
    Wedge15Vector f;
    double v = 0.0;
    EXPECT_TRUE(Wedge15InternalForce(el.d, kRubber, u, &p, &f, &v));
    return v;
  };
  Wedge15Tangent t;
  ASSERT_TRUE(Wedge15ForceAndTangent(el.d, kRubber, el.u, &p, &t));
  const Eigen::MatrixXd K_fd = CentralDifferenceJacobian(force, el.u, 1e-8);
  const Eigen::VectorXd g_fd = CentralDifferenceGradient(volume, el.u, 1e-8);
  std::printf("    two-field: |K_uu - df/du| / |K_uu| = %.2g, |g - dv/du| / |g| = %.2g\n",
              (t.K - K_fd).norm() / t.K.norm(), (t.g - g_fd).norm() / t.g.norm());
  EXPECT_TRUE(MatchesCentralDifferences(t.K, K_fd, 1e-6));
  EXPECT_TRUE(MatchesCentralDifferences(t.g, g_fd, 1e-6));
  EXPECT_NEAR(t.volume, volume(el.u), 1e-15);
}

TEST(Wedge15Element, InvertedElementIsRefused) {
  const WedgeMesh15 mesh = Patch();
  Wedge15Coordinates X = ElementX(mesh, 0);
  X.col(2) *= -1.0;   // mirrored: negative Jacobian
  Wedge15ReferenceData d;
  EXPECT_FALSE(MakeWedge15ReferenceData(X, &d));
  ASSERT_TRUE(MakeWedge15ReferenceData(ElementX(mesh, 0), &d));
  Wedge15Vector u = Wedge15Vector::Zero();
  for (int a = 0; a < 15; ++a) u(3 * a + 2) = -2.0 * mesh.nodes_m[mesh.wedges[0][a]].z();   // z -> -z
  Wedge15Vector f;
  EXPECT_FALSE(Wedge15InternalForce(d, kRubber, u, nullptr, &f));
}

}  // namespace
}  // namespace simchair::solid_element_test
