// Patch tests of the rubber FE model (fe/planar_rubber_contact_model.h) on
// unstructured CGAL meshes: a homogeneous deformation prescribed on the
// boundary is reproduced exactly inside (nodes and stresses, 1e-8), plane
// strain and axisymmetric; the reaction equals the closed-form first Piola
// stress times the edge; and 30 % unconfined compression of the reference
// rubbers changes the volume by less than 0.5 %.
#include <gtest/gtest.h>

#include <cmath>

#include "fe/planar_rubber_contact_model.h"

namespace simchair::large_strain_patch_test {
namespace {

const HyperelasticMaterial kMooneyRivlin{0.55e6, 0.14e6, 1.0e9};
const HyperelasticMaterial kNeoHookean{0.40e6, 0.0, 0.8e9};

TriangleMesh6 SquareMesh(double x0, double size) {
  RubberProfile p;
  p.vertices_m = {{x0, 0.0}, {x0 + size, 0.0}, {x0 + size, size}, {x0, size}};
  p.edge_kinds.assign(4, ProfileEdgeKind::kFree);
  MeshSizing s;
  s.element_size_m = size / 3.0;
  s.contact_element_size_m = size / 3.0;
  return MeshRubberSection(p, s);
}

bool OnBoundary(const TriangleMesh6& m, int node) {
  for (const auto& e : m.boundary)
    for (int k : e.nodes)
      if (k == node) return true;
  return false;
}

void RunPatch(PlanarKinematics kin, const HyperelasticMaterial& mat) {
  const double size = 0.01, x0 = kin == PlanarKinematics::kAxisymmetric ? 0.02 : 0.0;
  RubberContactProblem p;
  p.mesh = SquareMesh(x0, size);
  p.material = mat;
  p.kinematics = kin;
  // Homogeneous F = [[a, b], [c, d]] (axisymmetric: no shear, hoop = a, and u_r = (a-1) r).
  Eigen::Matrix2d F;
  if (kin == PlanarKinematics::kPlaneStrain) F << 1.15, 0.2, -0.05, 0.8;
  else F << 1.1, 0.0, 0.0, 0.75;
  int interior = 0;
  for (size_t k = 0; k < p.mesh.nodes_m.size(); ++k) {
    const Eigen::Vector2d u = (F - Eigen::Matrix2d::Identity()) * p.mesh.nodes_m[k];
    if (OnBoundary(p.mesh, static_cast<int>(k))) {
      p.prescribed.emplace_back(2 * k, u.x());
      p.prescribed.emplace_back(2 * k + 1, u.y());
    } else {
      ++interior;
    }
  }
  ASSERT_GT(interior, 3);
  p.newton.verbose = getenv("RUBBER_VERBOSE") != nullptr;
  const Log log(p.newton.verbose ? Log::Level::kVerbose : Log::Level::kQuiet);
  PlanarRubberContactModel model(p);
  model.AdvanceTo(0.25, log);
  model.AdvanceTo(1.0, log);
  for (size_t k = 0; k < p.mesh.nodes_m.size(); ++k) {
    const Eigen::Vector2d exact = (F - Eigen::Matrix2d::Identity()) * p.mesh.nodes_m[k];
    EXPECT_LT((model.displacement().segment<2>(2 * k) - exact).norm(), 1e-8 * size) << "node " << k;
  }
  // Uniform stress: every element's von Mises equals the closed form.
  Eigen::Matrix3d F3 = Eigen::Matrix3d::Identity();
  F3.topLeftCorner<2, 2>() = F;
  if (kin == PlanarKinematics::kAxisymmetric) F3(2, 2) = F(0, 0);
  const Eigen::Matrix3d sigma = CauchyStress(mat, F3);
  const VtkUnstructuredGrid g = model.DeformedGrid();
  for (Eigen::Index e = 0; e < g.cell_data[0].values.rows(); ++e) {
    EXPECT_NEAR(g.cell_data[0].values(e, 0), VonMises_Pa(sigma), 1e-8 * sigma.norm());
    EXPECT_NEAR(g.cell_data[1].values(e, 0), -sigma.trace() / 3.0, 1e-8 * sigma.norm());
  }
}

TEST(LargeStrainPatch, PlaneStrainMooneyRivlin) { RunPatch(PlanarKinematics::kPlaneStrain, kMooneyRivlin); }
TEST(LargeStrainPatch, PlaneStrainNeoHookean) { RunPatch(PlanarKinematics::kPlaneStrain, kNeoHookean); }
TEST(LargeStrainPatch, AxisymmetricMooneyRivlin) { RunPatch(PlanarKinematics::kAxisymmetric, kMooneyRivlin); }
TEST(LargeStrainPatch, AxisymmetricNeoHookean) { RunPatch(PlanarKinematics::kAxisymmetric, kNeoHookean); }

// Plane-strain unconfined compression between frictionless platens by 30 %:
// free lateral edge, so the stress is uniaxial, sigma_22 = -P22 (reaction) and
// the volume change is tiny for the reference bulk moduli.
void RunCompression(const HyperelasticMaterial& mat) {
  const double size = 0.01;
  RubberContactProblem p;
  p.mesh = SquareMesh(0.0, size);
  p.material = mat;
  for (size_t k = 0; k < p.mesh.nodes_m.size(); ++k) {
    const Eigen::Vector2d X = p.mesh.nodes_m[k];
    if (std::abs(X.y()) < 1e-12) p.prescribed.emplace_back(2 * k + 1, 0.0);
    if (std::abs(X.y() - size) < 1e-12) p.prescribed.emplace_back(2 * k + 1, -0.3 * size);
    if (std::abs(X.x()) < 1e-12) p.prescribed.emplace_back(2 * k, 0.0);
  }
  p.newton.verbose = getenv("RUBBER_VERBOSE") != nullptr;
  PlanarRubberContactModel model(p);
  for (int i = 1; i <= 5; ++i) model.AdvanceTo(i / 5.0, Log(p.newton.verbose ? Log::Level::kVerbose : Log::Level::kQuiet));
  const double dv = model.Volume() / model.ReferenceVolume() - 1.0;
  EXPECT_LT(std::abs(dv), 0.005);
  // Homogeneous solution: lambda_2 = 0.7, lambda_1 from sigma_11 = 0 with lambda_3 = 1.
  const Eigen::VectorXd& u = model.displacement();
  double lambda1 = 0.0;
  for (size_t k = 0; k < p.mesh.nodes_m.size(); ++k)
    if (std::abs(p.mesh.nodes_m[k].x() - size) < 1e-12) lambda1 = 1.0 + u(2 * k) / size;
  Eigen::Matrix3d F = Eigen::Vector3d(lambda1, 0.7, 1.0).asDiagonal();
  const Eigen::Matrix3d sigma = CauchyStress(mat, F);
  EXPECT_LT(std::abs(sigma(0, 0)), 1e-8 * std::abs(sigma(1, 1)));  // traction-free side
  EXPECT_NEAR(dv, F.determinant() - 1.0, 1e-10);
  // Platen force: the y reactions of the top nodes add up to P_22 times the
  // reference width, P_22 = J sigma_22 / lambda_2.
  const Eigen::VectorXd r = model.ReactionForces();
  double platen = 0.0;
  for (size_t k = 0; k < p.mesh.nodes_m.size(); ++k)
    if (std::abs(p.mesh.nodes_m[k].y() - size) < 1e-12) platen += r(2 * k + 1);
  const double P22 = F.determinant() * sigma(1, 1) / 0.7;
  EXPECT_NEAR(platen, P22 * size, 1e-8 * std::abs(P22 * size));
}

TEST(LargeStrainPatch, UnconfinedCompressionVolumeChangeMooneyRivlin) { RunCompression(kMooneyRivlin); }
TEST(LargeStrainPatch, UnconfinedCompressionVolumeChangeNeoHookean) { RunCompression(kNeoHookean); }

}  // namespace
}  // namespace simchair::large_strain_patch_test
