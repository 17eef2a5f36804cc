#include "meshes/whole_section_mesh.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {

TriangleMesh6 WholeSectionFromHalf(const TriangleMesh6& half) {
  const int n = static_cast<int>(half.nodes_m.size());
  double extent = 0.0;
  for (const auto& x : half.nodes_m) extent = std::max(extent, x.cwiseAbs().maxCoeff());
  const double on_line = 1e-12 * extent;
  std::vector<bool> on_symmetry(n, false);
  for (const BoundaryEdge6& e : half.boundary) {
    if (e.kind != ProfileEdgeKind::kSymmetry) continue;
    for (int k : e.nodes) {
      if (std::abs(half.nodes_m[k].x()) > on_line) {
        std::ostringstream s;
        s << "whole section from its half: symmetry edge node " << k << " at x = " << half.nodes_m[k].x()
          << " m, expected on the symmetry line x = 0";
        throw InputError(s.str());
      }
      on_symmetry[k] = true;
    }
  }
  bool any = false;
  for (bool b : on_symmetry) any = any || b;
  if (!any) throw InputError("whole section from its half: the half mesh has no symmetry edge (x = 0)");
  for (int k = 0; k < n; ++k)
    if (half.nodes_m[k].x() < -on_line) {
      std::ostringstream s;
      s << "whole section from its half: node " << k << " at x = " << half.nodes_m[k].x()
        << " m, expected the half in x >= 0";
      throw InputError(s.str());
    }
  TriangleMesh6 whole;
  whole.nodes_m = half.nodes_m;
  std::vector<int> mirror(n);
  for (int k = 0; k < n; ++k) {
    if (on_symmetry[k]) {
      mirror[k] = k;
      continue;
    }
    mirror[k] = static_cast<int>(whole.nodes_m.size());
    whole.nodes_m.emplace_back(-half.nodes_m[k].x(), half.nodes_m[k].y());
  }
  whole.triangles = half.triangles;
  // Mirrored, corners 0 2 1 and mid-sides 20 12 01 keep it counter-clockwise.
  for (const auto& t : half.triangles)
    whole.triangles.push_back({mirror[t[0]], mirror[t[2]], mirror[t[1]], mirror[t[5]], mirror[t[4]], mirror[t[3]]});
  for (const BoundaryEdge6& e : half.boundary) {
    if (e.kind == ProfileEdgeKind::kSymmetry) continue;
    whole.boundary.push_back(e);
    // The mirror image runs the other way, so that the domain stays on its left.
    whole.boundary.push_back({{mirror[e.nodes[2]], mirror[e.nodes[1]], mirror[e.nodes[0]]}, e.kind});
  }
  return whole;
}

}  // namespace simchair
