#include "meshes/segment_wedge_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.h"
#include "meshes/wedge15_shape_functions.h"

namespace simchair {
namespace {

void RequirePositive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream s;
    s << "segment sweep: " << what << " = " << v << ": expected a positive length in m";
    throw InputError(s.str());
  }
}

// Layer planes s_0 = 0 < ... < s_n = half_length from the graded size h(s).
std::vector<double> LayerPlanes(const SegmentSweep& w) {
  RequirePositive(w.half_length_m, "half_length");
  RequirePositive(w.layer_size_m, "layer_size");
  RequirePositive(w.contact_layer_size_m, "contact_layer_size");
  const double h_c = std::min(w.contact_layer_size_m, w.layer_size_m);
  std::vector<double> s = {0.0};
  while (s.back() < w.half_length_m * (1.0 - 1e-9)) {
    const double h = std::min(w.layer_size_m, h_c + w.grading * std::max(0.0, s.back() - w.contact_length_m));
    s.push_back(s.back() + h);
  }
  // The last step overshoots by less than a layer: scale onto [0, half_length].
  const double scale = w.half_length_m / s.back();
  for (double& v : s) v *= scale;
  return s;
}

// The quad faces of one swept boundary edge (p -> q, domain on its left) in
// layer k, outward by the right-hand rule (q - p) x Z.
SegmentFace QuadFace(const std::array<int, 3>& e, int k, int ns, const std::vector<int>& vertical, int element,
                     SegmentFaceKind kind) {
  const int b = k * ns, t = (k + 1) * ns;
  SegmentFace f;
  f.nodes = {b + e[0], b + e[2], t + e[2], t + e[0], b + e[1], vertical[k * ns + e[2]], t + e[1],
             vertical[k * ns + e[0]]};
  f.node_count = 8;
  f.kind = kind;
  f.element = element;
  return f;
}

SegmentFaceKind FromEdgeKind(ProfileEdgeKind k) {
  switch (k) {
    case ProfileEdgeKind::kBonded:
      return SegmentFaceKind::kBonded;
    case ProfileEdgeKind::kSymmetry:
      return SegmentFaceKind::kSectionSymmetry;
    case ProfileEdgeKind::kFree:
      break;
  }
  return SegmentFaceKind::kFree;
}

}  // namespace

Eigen::Vector3d SegmentSweep::AxisPoint_m() const {
  const Eigen::Vector2d q = reference_point_m - radius_m * RadialDirection();
  return Eigen::Vector3d(q.x(), q.y(), 0.0);
}

Eigen::Vector3d SweptPoint(const Eigen::Vector2d& p, double s, const SegmentSweep& sweep) {
  const double R = sweep.radius_m;
  if (R == 0.0) return Eigen::Vector3d(p.x(), p.y(), s);
  const Eigen::Vector2d& d = sweep.axis_direction;
  const Eigen::Vector2d m = sweep.RadialDirection(), o = sweep.reference_point_m;
  const double a = d.dot(p - o), rho = R + m.dot(p - o), th = s / R;
  const Eigen::Vector2d q = o + a * d + (rho * std::cos(th) - R) * m;
  return Eigen::Vector3d(q.x(), q.y(), rho * std::sin(th));
}

Eigen::Vector3d SweptPoint(double x, double y, double s, double R) {
  SegmentSweep sweep;
  sweep.radius_m = R;
  return SweptPoint(Eigen::Vector2d(x, y), s, sweep);
}

WedgeMesh15 SweepSection(const TriangleMesh6& section, const SegmentSweep& sweep) {
  WedgeMesh15 mesh;
  mesh.radius_m = sweep.radius_m;
  if (!(std::abs(sweep.axis_direction.norm() - 1.0) <= 1e-12)) {
    std::ostringstream s;
    s << "segment sweep: axis direction (" << sweep.axis_direction.x() << ", " << sweep.axis_direction.y()
      << "): expected a unit vector in the section plane";
    throw InputError(s.str());
  }
  mesh.layer_s_m = LayerPlanes(sweep);
  const int n = static_cast<int>(mesh.layer_s_m.size()) - 1;
  const int ns = static_cast<int>(section.nodes_m.size());
  for (const auto& p : section.nodes_m) {
    if (sweep.radius_m != 0.0 &&
        !(1.0 + sweep.RadialDirection().dot(p - sweep.reference_point_m) / sweep.radius_m > 0.0)) {
      std::ostringstream s;
      s << "segment sweep: radius " << sweep.radius_m << " m does not clear the section point (" << p.x() << ", "
        << p.y() << ") m (expected the sweep axis outside the section)";
      throw InputError(s.str());
    }
  }
  for (int k = 0; k <= n; ++k)
    for (const auto& p : section.nodes_m) mesh.nodes_m.push_back(SweptPoint(p, mesh.layer_s_m[k], sweep));
  // Vertical mid-side nodes: one per section corner per layer, at the layer's mid-arc.
  std::vector<int> vertical(static_cast<size_t>(n) * ns, -1);
  for (int k = 0; k < n; ++k) {
    const double s_mid = 0.5 * (mesh.layer_s_m[k] + mesh.layer_s_m[k + 1]);
    for (const auto& t : section.triangles)
      for (int c = 0; c < 3; ++c) {
        int& id = vertical[k * ns + t[c]];
        if (id >= 0) continue;
        id = static_cast<int>(mesh.nodes_m.size());
        const Eigen::Vector2d& p = section.nodes_m[t[c]];
        mesh.nodes_m.push_back(SweptPoint(p, s_mid, sweep));
      }
  }
  const int nt = static_cast<int>(section.triangles.size());
  for (int k = 0; k < n; ++k) {
    const int b = k * ns, t = (k + 1) * ns;
    for (const auto& tri : section.triangles) {
      mesh.wedges.push_back({b + tri[0], b + tri[1], b + tri[2], t + tri[0], t + tri[1], t + tri[2], b + tri[3],
                             b + tri[4], b + tri[5], t + tri[3], t + tri[4], t + tri[5], vertical[k * ns + tri[0]],
                             vertical[k * ns + tri[1]], vertical[k * ns + tri[2]]});
    }
  }
  // Which triangle each boundary edge belongs to (for the faces' elements).
  std::map<std::pair<int, int>, int> edge_triangle;
  for (int e = 0; e < nt; ++e)
    for (int c = 0; c < 3; ++c) edge_triangle[std::minmax(section.triangles[e][c], section.triangles[e][(c + 1) % 3])] = e;
  for (int k = 0; k < n; ++k)
    for (const auto& e : section.boundary)
      mesh.faces.push_back(QuadFace(e.nodes, k, ns, vertical, k * nt + edge_triangle.at(std::minmax(e.nodes[0], e.nodes[2])),
                                    FromEdgeKind(e.kind)));
  for (int e = 0; e < nt; ++e) {
    const auto& w0 = mesh.wedges[e];
    const auto& w1 = mesh.wedges[(n - 1) * nt + e];
    // Symmetry plane: normal -Z, so the corners clockwise in x-y; end face +Z.
    mesh.faces.push_back({{w0[0], w0[2], w0[1], w0[8], w0[7], w0[6], -1, -1}, 6, SegmentFaceKind::kSegmentSymmetry, e});
    mesh.faces.push_back(
        {{w1[3], w1[4], w1[5], w1[9], w1[10], w1[11], -1, -1}, 6, SegmentFaceKind::kEndFace, (n - 1) * nt + e});
  }
  return mesh;
}

double WedgeMesh15::Volume_m3() const {
  const auto rule = Wedge15GaussRule();
  double v = 0.0;
  Wedge15Shape N;
  Wedge15ShapeDerivatives dN;
  for (const auto& w : wedges) {
    Eigen::Matrix<double, 15, 3> X;
    for (int a = 0; a < kWedge15Nodes; ++a) X.row(a) = nodes_m[w[a]].transpose();
    for (const auto& g : rule) {
      Wedge15ShapeFunctions(g.xi, g.eta, g.zeta, &N, &dN);
      v += g.weight * (X.transpose() * dN).determinant();
    }
  }
  return v;
}

WedgeMeshQuality WedgeMesh15::Quality(double min_section_angle_deg) const {
  WedgeMeshQuality q;
  q.min_section_angle_deg = min_section_angle_deg;
  q.min_scaled_jacobian = 1.0;
  // Per corner: its two neighbours in its triangle (ccw) and its vertical partner.
  constexpr std::array<std::array<int, 3>, 6> kCorner = {
      {{1, 2, 3}, {2, 0, 4}, {0, 1, 5}, {5, 4, 0}, {3, 5, 1}, {4, 3, 2}}};
  for (const auto& w : wedges) {
    double lo = 1e300, hi = 0.0;
    for (int c = 0; c < 6; ++c) {
      const Eigen::Vector3d x = nodes_m[w[c]];
      const Eigen::Vector3d e1 = nodes_m[w[kCorner[c][0]]] - x, e2 = nodes_m[w[kCorner[c][1]]] - x,
                            e3 = nodes_m[w[kCorner[c][2]]] - x;
      q.min_scaled_jacobian =
          std::min(q.min_scaled_jacobian, e1.cross(e2).dot(e3) / (e1.norm() * e2.norm() * e3.norm()));
      for (const auto& e : {e1, e2, e3}) lo = std::min(lo, e.norm()), hi = std::max(hi, e.norm());
    }
    q.max_aspect_ratio = std::max(q.max_aspect_ratio, hi / lo);
  }
  return q;
}

}  // namespace simchair
