// The insert's 3-D segment mesh (meshes/segment_wedge_mesh.h): the section
// swept into 15-node wedges. Its isoparametric volume against Pappus' closed
// form, node and face counts from the section's, the faces' tags and
// orientation, the layers graded towards the head, and the element quality.
#include "meshes/segment_wedge_mesh.h"
#include "meshes/whole_section_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "meshes/wedge15_shape_functions.h"

namespace simchair::segment_wedge_mesh_test {
namespace {

constexpr double kHalfWidth = 0.02, kThickness = 0.015;

TriangleMesh6 Section() {
  MeshSizing s;
  s.element_size_m = 0.006;
  s.contact_element_size_m = 0.003;
  s.contact_centre_m = Eigen::Vector2d(0.0, kThickness);
  s.contact_radius_m = 0.005;
  return MeshRubberSection(RectangularInsertHalfProfile(kHalfWidth, kThickness), s);
}

SegmentSweep Sweep(double radius_m) {
  SegmentSweep w;
  w.radius_m = radius_m;
  w.half_length_m = 0.04;
  w.layer_size_m = 0.01;
  w.contact_layer_size_m = 0.003;
  w.contact_length_m = 0.006;
  return w;
}

TEST(Wedge15ShapeFunctions, PartitionOfUnityKroneckerAndDerivatives) {
  // Natural coordinates of the 15 nodes.
  const double c[15][3] = {{0, 0, -1}, {1, 0, -1}, {0, 1, -1}, {0, 0, 1},  {1, 0, 1},   {0, 1, 1},  {.5, 0, -1}, {.5, .5, -1},
                           {0, .5, -1}, {.5, 0, 1}, {.5, .5, 1}, {0, .5, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  Wedge15Shape N;
  Wedge15ShapeDerivatives dN;
  for (int a = 0; a < 15; ++a) {
    Wedge15ShapeFunctions(c[a][0], c[a][1], c[a][2], &N, &dN);
    for (int b = 0; b < 15; ++b) EXPECT_NEAR(N(b), a == b ? 1.0 : 0.0, 1e-14) << a << " " << b;
  }
  const double x[3] = {0.21, 0.33, -0.4}, h = 1e-6;
  Wedge15ShapeFunctions(x[0], x[1], x[2], &N, &dN);
  EXPECT_NEAR(N.sum(), 1.0, 1e-14);
  for (int k = 0; k < 3; ++k) {
    double p[3] = {x[0], x[1], x[2]}, m[3] = {x[0], x[1], x[2]};
    p[k] += h, m[k] -= h;
    Wedge15Shape Np, Nm;
    Wedge15ShapeDerivatives unused;
    Wedge15ShapeFunctions(p[0], p[1], p[2], &Np, &unused);
    Wedge15ShapeFunctions(m[0], m[1], m[2], &Nm, &unused);
    EXPECT_LT(((Np - Nm) / (2 * h) - dN.col(k)).cwiseAbs().maxCoeff(), 1e-8) << k;
  }
}

TEST(SegmentWedgeMesh, StraightPrismHasTheSectionsVolumeAndCounts) {
  const TriangleMesh6 section = Section();
  const WedgeMesh15 mesh = SweepSection(section, Sweep(0.0));
  const int n = static_cast<int>(mesh.layer_s_m.size()) - 1;
  const size_t nt = section.triangles.size(), ns = section.nodes_m.size();
  std::set<int> corners;
  for (const auto& t : section.triangles) corners.insert({t[0], t[1], t[2]});
  EXPECT_EQ(mesh.wedges.size(), n * nt);
  EXPECT_EQ(mesh.nodes_m.size(), (n + 1) * ns + n * corners.size());
  EXPECT_EQ(mesh.faces.size(), n * section.boundary.size() + 2 * nt);
  EXPECT_NEAR(mesh.Volume_m3(), kHalfWidth * kThickness * 0.04, 1e-12 * kHalfWidth * kThickness * 0.04);
  // Graded: the first layer the contact size, never longer than the element size.
  EXPECT_DOUBLE_EQ(mesh.layer_s_m.back(), 0.04);
  EXPECT_NEAR(mesh.layer_s_m[1], 0.003, 0.0005);
  for (int k = 0; k < n; ++k) EXPECT_LE(mesh.layer_s_m[k + 1] - mesh.layer_s_m[k], 0.01 + 1e-12);
  EXPECT_LT(mesh.layer_s_m[1], mesh.layer_s_m[n] - mesh.layer_s_m[n - 1]);
  // Every node used by an element.
  std::vector<int> used(mesh.nodes_m.size(), 0);
  for (const auto& w : mesh.wedges)
    for (int a : w) ++used[a];
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
}

TEST(SegmentWedgeMesh, FacesAreTaggedAndPointOutwards) {
  const WedgeMesh15 mesh = SweepSection(Section(), Sweep(0.0));
  std::map<SegmentFaceKind, double> area;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.nodes_m[f.nodes[0]], b = mesh.nodes_m[f.nodes[1]], c = mesh.nodes_m[f.nodes[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (f.node_count == 8) n = 0.5 * ((b - a).cross(c - a) + (c - a).cross(mesh.nodes_m[f.nodes[3]] - a));
    const double A = f.node_count == 8 ? n.norm() : 0.5 * n.norm();
    area[f.kind] += A;
    // Outward: from the element's centroid to the face.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 6; ++k) centroid += mesh.nodes_m[mesh.wedges[f.element][k]] / 6.0;
    EXPECT_GT(n.dot(a - centroid), 0.0);
    switch (f.kind) {
      case SegmentFaceKind::kBonded: EXPECT_NEAR(a.y(), 0.0, 1e-15); break;
      case SegmentFaceKind::kSectionSymmetry: EXPECT_NEAR(a.x(), 0.0, 1e-15); break;
      case SegmentFaceKind::kSegmentSymmetry: EXPECT_NEAR(a.z(), 0.0, 1e-15); break;
      case SegmentFaceKind::kEndFace: EXPECT_NEAR(a.z(), 0.04, 1e-15); break;
      case SegmentFaceKind::kFree: break;
    }
  }
  EXPECT_NEAR(area[SegmentFaceKind::kBonded], kHalfWidth * 0.04, 1e-12);
  EXPECT_NEAR(area[SegmentFaceKind::kSectionSymmetry], kThickness * 0.04, 1e-12);
  EXPECT_NEAR(area[SegmentFaceKind::kFree], (kHalfWidth + kThickness) * 0.04, 1e-12);
  EXPECT_NEAR(area[SegmentFaceKind::kSegmentSymmetry], kHalfWidth * kThickness, 1e-12);
  EXPECT_NEAR(area[SegmentFaceKind::kEndFace], kHalfWidth * kThickness, 1e-12);
}

TEST(SegmentWedgeMesh, CurvedSweepHasPappusVolumeBothSides) {
  const TriangleMesh6 section = Section();
  const double A = kHalfWidth * kThickness, yc = 0.5 * kThickness;
  for (double R : {0.6, -0.6, 0.05}) {
    const WedgeMesh15 mesh = SweepSection(section, Sweep(R));
    const double pappus = 0.04 * A * (1.0 + yc / R);
    // Quadratic interpolation of the arcs between layers: O((h / R)^4).
    EXPECT_NEAR(mesh.Volume_m3(), pappus, (std::abs(R) < 0.1 ? 1e-5 : 1e-8) * pappus) << R;
    // Bonded nodes on the circle of radius |R| about the axis (Y, Z) = (-R, 0).
    for (const auto& f : mesh.faces)
      if (f.kind == SegmentFaceKind::kBonded)
        for (int k = 0; k < 8; ++k) {
          const Eigen::Vector3d& x = mesh.nodes_m[f.nodes[k]];
          EXPECT_NEAR(std::hypot(x.y() + R, x.z()), std::abs(R), 1e-14);
        }
  }
  EXPECT_THROW(SweepSection(section, Sweep(-0.01)), InputError);  // the axis inside the section
}

// About an axis oblique to the section (the wheel's axis for the hold-down
// insert, 30.9 deg off its section's x): every node at its section point's
// distance from the axis and its coordinate along it; the volume Pappus'
// theta A rho_c. The whole section (the sweep breaks its symmetry).
TEST(SegmentWedgeMesh, SweepAboutAnObliqueAxisKeepsEachPointsRadiusAndHasPappusVolume) {
  const TriangleMesh6 section = WholeSectionFromHalf(Section());
  const double alpha = 30.944 * M_PI / 180.0, A = 2.0 * kHalfWidth * kThickness;
  const Eigen::Vector2d o(0.0, kThickness), m(std::sin(alpha), -std::cos(alpha));
  for (double R : {0.6, 2.5}) {
    SegmentSweep w = Sweep(R);
    w.axis_direction = Eigen::Vector2d(m.y(), -m.x());
    w.reference_point_m = o;
    const WedgeMesh15 mesh = SweepSection(section, w);
    const Eigen::Vector3d q = w.AxisPoint_m(), d(w.axis_direction.x(), w.axis_direction.y(), 0.0);
    for (int k = 0; k < static_cast<int>(section.nodes_m.size()); ++k) {
      const Eigen::Vector2d p = section.nodes_m[k];
      const double rho = R + m.dot(p - o), a = w.axis_direction.dot(p - o);
      for (int layer : {0, static_cast<int>(mesh.layer_s_m.size()) - 1}) {
        const Eigen::Vector3d x = mesh.nodes_m[layer * section.nodes_m.size() + k] - q;
        EXPECT_NEAR((x - x.dot(d) * d).norm(), rho, 1e-14);
        EXPECT_NEAR(x.dot(d) - (o - Eigen::Vector2d(q.x(), q.y())).dot(w.axis_direction), a, 1e-14);
      }
    }
    // The section's centroid radius: R + m . (centroid - o), the centroid (0, t/2).
    const double rho_c = R + m.dot(Eigen::Vector2d(0.0, 0.5 * kThickness) - o);
    const double pappus = (0.04 / R) * A * rho_c;
    EXPECT_NEAR(mesh.Volume_m3(), pappus, 1e-8 * pappus) << R;
    EXPECT_GT(mesh.Volume_m3(), 0.04 * A) << R;   // the rubber lies outside the contact point's radius
  }
  SegmentSweep not_unit = Sweep(0.6);
  not_unit.axis_direction = Eigen::Vector2d(1.0, 1.0);
  EXPECT_THROW(SweepSection(section, not_unit), InputError);
}

TEST(SegmentWedgeMesh, QualityIsReportedAsFor2D) {
  const TriangleMesh6 section = Section();
  const WedgeMesh15 mesh = SweepSection(section, Sweep(0.6));
  const WedgeMeshQuality q = mesh.Quality(section.MinimumAngle_deg());
  std::printf("    %zu wedges, %zu nodes: min section angle %.1f deg, max aspect %.2f, min scaled Jacobian %.3f\n",
              mesh.wedges.size(), mesh.nodes_m.size(), q.min_section_angle_deg, q.max_aspect_ratio,
              q.min_scaled_jacobian);
  EXPECT_GE(q.min_section_angle_deg, 24.9);
  // A right prism over a triangle with angles >= 25 deg: sin(25 deg) and more.
  EXPECT_GT(q.min_scaled_jacobian, std::sin(24.9 * M_PI / 180.0) * 0.99);
  EXPECT_LT(q.max_aspect_ratio, 8.0);
  EXPECT_GT(q.max_aspect_ratio, 1.0);
}

TEST(SegmentWedgeMesh, BadSweepIsAnInputError) {
  SegmentSweep w = Sweep(0.0);
  w.half_length_m = 0.0;
  EXPECT_THROW(SweepSection(Section(), w), InputError);
  w = Sweep(0.0);
  w.layer_size_m = -1.0;
  EXPECT_THROW(SweepSection(Section(), w), InputError);
}

}  // namespace
}  // namespace simchair::segment_wedge_mesh_test
