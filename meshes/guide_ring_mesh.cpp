#include "meshes/guide_ring_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

[[noreturn]] void ThrowBad(const std::string& key, double value, const std::string& expected) {
  std::ostringstream out;
  out << "[guide_ring.steel]." << key << " = " << value << ": expected " << expected;
  throw InputError(out.str());
}


void CheckSteel(const GuideRingSteelParameters& steel) {
  if (!(steel.radius_m > 0.0) || !std::isfinite(steel.radius_m)) ThrowBad("radius", steel.radius_m, "a radius > 0 m");
  if (steel.feet < 3) ThrowBad("feet", steel.feet, "at least 3 feet");
  if (!(steel.foot_length_m > 0.0) || !std::isfinite(steel.foot_length_m)) {
    ThrowBad("foot_length", steel.foot_length_m, "a length > 0 m");
  }
  if (steel.load_points < 2) ThrowBad("load_points", steel.load_points, "at least 2 (a foot and mid-segment)");
  if (steel.elements_per_segment < 1) ThrowBad("elements_per_segment", steel.elements_per_segment, "at least 1");
  if (steel.elements_per_foot < 1) ThrowBad("elements_per_foot", steel.elements_per_foot, "at least 1");
}

// The angles within segment 0 that must be nodes: the load angles and their
// mirror images about mid-segment, and both feet; sorted, near-equal ones
// merged, the last exactly `segment`.
std::vector<double> RequiredRingAngles(const std::vector<double>& load_theta_rad, double segment) {
  std::vector<double> required;
  for (double t : load_theta_rad) {
    required.push_back(std::min(t, segment));
    required.push_back(std::max(segment - t, 0.0));
  }
  required.push_back(0.0);
  required.push_back(segment);
  std::sort(required.begin(), required.end());
  const double merge_tolerance = 1e-9 * segment;
  std::vector<double> unique;
  for (double t : required) {
    if (unique.empty() || t - unique.back() > merge_tolerance) unique.push_back(t);
  }
  unique.back() = segment;
  return unique;
}

// The node angles of one segment, in [0, segment): the required angles, and
// between them even subdivisions no longer than max_step. The pattern is
// symmetric because the interval lengths are.
std::vector<double> SegmentNodePattern(const std::vector<double>& required, double max_step) {
  std::vector<double> pattern;
  for (size_t k = 0; k + 1 < required.size(); ++k) {
    const double a = required[k];
    const double b = required[k + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / max_step - 1e-9)));
    for (int p = 0; p < pieces; ++p) pattern.push_back(a + (b - a) * p / pieces);
  }
  return pattern;
}

// The ring's nodes, segment by segment, and the closed ring of elements.
void AddRing(const GuideRingSteelParameters& steel, const std::vector<double>& pattern, double segment,
             GuideRingBeamMesh* mesh) {
  const int per_segment = static_cast<int>(pattern.size());
  for (int s = 0; s < steel.feet; ++s) {
    for (int p = 0; p < per_segment; ++p) {
      const int n = s * per_segment + p;
      const double theta = s * segment + pattern[static_cast<size_t>(p)];
      mesh->ring_node_theta_rad[static_cast<size_t>(n)] = theta;
      mesh->p_R_nodes.row(n) = (steel.radius_m * RingRadialUnit(theta)).transpose();
    }
  }
  for (int n = 0; n < mesh->ring_node_count; ++n) {
    GuideRingBeamMesh::Element e;
    e.node_1 = n;
    e.node_2 = (n + 1) % mesh->ring_node_count;
    e.member = GuideRingBeamMesh::Member::kRing;
    e.z_reference_R = Eigen::Vector3d::UnitZ();  // RHS height vertical
    mesh->elements.push_back(e);
  }
}

// A foot rising from the ring node at each foot angle; its nodes follow the
// ring's.
void AddFeet(const GuideRingSteelParameters& steel, int per_segment, double segment, GuideRingBeamMesh* mesh) {
  const int foot_nodes_each = steel.elements_per_foot;  // excluding the shared ring node
  int next = mesh->ring_node_count;
  for (int f = 0; f < steel.feet; ++f) {
    const int ring_node = f * per_segment;  // pattern[0] == 0
    const double theta = f * segment;
    mesh->foot_ring_nodes.push_back(ring_node);
    int previous = ring_node;
    for (int k = 1; k <= foot_nodes_each; ++k) {
      const int n = next++;
      Eigen::Vector3d p = steel.radius_m * RingRadialUnit(theta);
      p.z() = steel.foot_length_m * k / foot_nodes_each;
      mesh->p_R_nodes.row(n) = p.transpose();
      GuideRingBeamMesh::Element e;
      e.node_1 = previous;
      e.node_2 = n;
      e.member = GuideRingBeamMesh::Member::kFoot;
      e.z_reference_R = RingRadialUnit(theta);  // foot RHS height radial
      mesh->elements.push_back(e);
      previous = n;
    }
    mesh->support_nodes.push_back(previous);
  }
}

// The ring node nearest to each load angle: the pattern holds each load angle
// exactly (within the merge tolerance).
void FindLoadNodes(const std::vector<double>& pattern, double segment, GuideRingBeamMesh* mesh) {
  const int per_segment = static_cast<int>(pattern.size());
  for (double t : mesh->load_theta_rad) {
    int best = 0;
    double best_distance = 1e300;
    for (int p = 0; p <= per_segment; ++p) {
      const double angle = p < per_segment ? pattern[static_cast<size_t>(p)] : segment;
      const double d = std::abs(angle - t);
      if (d < best_distance) {
        best_distance = d;
        best = p % per_segment + (p == per_segment ? per_segment : 0);
      }
    }
    mesh->load_nodes.push_back(best % mesh->ring_node_count);
  }
}

}  // namespace

Eigen::Vector3d RingRadialUnit(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }
Eigen::Vector3d RingTangentialUnit(double theta) { return {-std::sin(theta), std::cos(theta), 0.0}; }

GuideRingBeamMesh MakeGuideRingBeamMesh(const GuideRingSteelParameters& steel,
                                        const GuideRingMeshOptions& options) {
  CheckSteel(steel);
  const double pi = std::numbers::pi;
  const double segment = 2.0 * pi / steel.feet;
  const double span = options.full_segment_load_points ? segment : 0.5 * segment;
  const int n_load = steel.load_points;

  GuideRingBeamMesh mesh;
  mesh.load_theta_rad.resize(static_cast<size_t>(n_load));
  for (int i = 0; i < n_load; ++i) mesh.load_theta_rad[static_cast<size_t>(i)] = span * i / (n_load - 1);
  const std::vector<double> pattern =
      SegmentNodePattern(RequiredRingAngles(mesh.load_theta_rad, segment), segment / steel.elements_per_segment);
  const int per_segment = static_cast<int>(pattern.size());
  mesh.ring_elements_per_segment = per_segment;
  mesh.ring_node_count = per_segment * steel.feet;
  mesh.p_R_nodes.resize(mesh.ring_node_count + steel.feet * steel.elements_per_foot, 3);
  mesh.ring_node_theta_rad.resize(static_cast<size_t>(mesh.ring_node_count));
  AddRing(steel, pattern, segment, &mesh);
  AddFeet(steel, per_segment, segment, &mesh);
  FindLoadNodes(pattern, segment, &mesh);
  return mesh;
}

}  // namespace simchair
