#include "meshes/rubber_profiles.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Proper or touching intersection of the closed segments p1p2 and q1q2.
bool SegmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                       const Eigen::Vector2d& q2) {
  const double scale = std::max({(p2 - p1).norm(), (q2 - q1).norm(), 1e-300});
  const double eps = 1e-12 * scale * scale;
  const double d1 = Cross(p2 - p1, q1 - p1), d2 = Cross(p2 - p1, q2 - p1);
  const double d3 = Cross(q2 - q1, p1 - q1), d4 = Cross(q2 - q1, p2 - q1);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  auto on_segment = [eps](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double d) {
    return std::abs(d) <= eps && (c - a).dot(c - b) <= eps;
  };
  return on_segment(p1, p2, q1, d1) || on_segment(p1, p2, q2, d2) || on_segment(q1, q2, p1, d3) ||
         on_segment(q1, q2, p2, d4);
}

void RequirePositive(double value, const std::string& key) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream s;
    s << key << " = " << value << ": expected a positive length in m";
    throw InputError(s.str());
  }
}

}  // namespace

double SignedArea(const std::vector<Eigen::Vector2d>& v) {
  double a = 0.0;
  for (size_t i = 0; i < v.size(); ++i) a += Cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * a;
}

void ValidateSimplePolygon(const std::vector<Eigen::Vector2d>& v, const std::string& key) {
  const size_t n = v.size();
  if (n < 3) throw InputError(key + ": a profile polygon needs at least 3 points, got " + std::to_string(n));
  for (size_t i = 0; i < n; ++i) {
    if (!v[i].allFinite()) throw InputError(key + ": point " + std::to_string(i) + " is not finite");
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they must not overlap (fold back).
        const size_t shared = (j == i + 1) ? j : i;
        const Eigen::Vector2d a = v[(shared + n - 1) % n], b = v[shared], c = v[(shared + 1) % n];
        if ((a - b).norm() == 0.0 || (c - b).norm() == 0.0)
          throw InputError(key + ": repeated point " + std::to_string(shared) + " in the profile polygon");
        if (std::abs(Cross(a - b, c - b)) <= 1e-12 * (a - b).norm() * (c - b).norm() && (a - b).dot(c - b) > 0.0)
          throw InputError(key + ": the profile polygon folds back on itself at point " + std::to_string(shared));
        continue;
      }
      if (SegmentsIntersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
        std::ostringstream s;
        s << key << ": the profile polygon is self-intersecting: edge " << i << "-" << (i + 1) % n << " crosses edge "
          << j << "-" << (j + 1) % n << " (expected a simple polygon)";
        throw InputError(s.str());
      }
    }
  }
  if (std::abs(SignedArea(v)) <= 0.0) throw InputError(key + ": the profile polygon has zero area");
}

RubberProfile RectangularInsertHalfProfile(double half_width_m, double thickness_m) {
  RequirePositive(half_width_m, "insert half width");
  RequirePositive(thickness_m, "insert thickness");
  RubberProfile p;
  p.vertices_m = {{0.0, 0.0}, {half_width_m, 0.0}, {half_width_m, thickness_m}, {0.0, thickness_m}};
  p.edge_kinds = {ProfileEdgeKind::kBonded, ProfileEdgeKind::kFree, ProfileEdgeKind::kFree,
                  ProfileEdgeKind::kSymmetry};
  return p;
}

RubberProfile RectangularInsertProfile(double width_m, double thickness_m) {
  RequirePositive(width_m, "insert width");
  RequirePositive(thickness_m, "insert thickness");
  RubberProfile p;
  const double h = 0.5 * width_m;
  p.vertices_m = {{-h, 0.0}, {h, 0.0}, {h, thickness_m}, {-h, thickness_m}};
  p.edge_kinds = {ProfileEdgeKind::kBonded, ProfileEdgeKind::kFree, ProfileEdgeKind::kFree, ProfileEdgeKind::kFree};
  return p;
}

namespace {
// Polar angles from `from` to `to` (inclusive) with chords of about chord(x).
std::vector<double> ArcAngles(double r, double from, double to,
                              const std::function<double(const Eigen::Vector2d&)>& chord) {
  std::vector<double> t = {from};
  while (t.back() < to) {
    const double a = t.back();
    const double h = std::max(chord(Eigen::Vector2d(r * std::cos(a), r * std::sin(a))), 1e-6 * r);
    t.push_back(a + h / r);
  }
  // Stretch uniformly so that the last angle is `to`, at least 4 chords.
  if (t.size() < 5) {
    t.clear();
    for (int i = 0; i <= 4; ++i) t.push_back(from + (to - from) * i / 4.0);
    return t;
  }
  const double scale = (to - from) / (t.back() - from);
  for (double& a : t) a = from + (a - from) * scale;
  t.back() = to;
  return t;
}
}  // namespace

RubberProfile AnnularSectorProfile(double inner_radius_m, double thickness_m, double from_rad, double to_rad,
                                   double max_chord_m) {
  RequirePositive(max_chord_m, "cushion chord length");
  return AnnularSectorProfile(inner_radius_m, thickness_m, from_rad, to_rad,
                              [max_chord_m](const Eigen::Vector2d&) { return max_chord_m; });
}

RubberProfile AnnularSectorProfile(double inner_radius_m, double thickness_m, double from_rad, double to_rad,
                                   const std::function<double(const Eigen::Vector2d&)>& chord_m) {
  RequirePositive(inner_radius_m, "tube outer radius");
  RequirePositive(thickness_m, "cushion thickness");
  if (!(to_rad > from_rad) || to_rad - from_rad > 2.0 * M_PI - 1e-9)
    throw InputError("annular sector: expected from < to < from + 2 pi");
  const double ro = inner_radius_m + thickness_m;
  RubberProfile p;
  // Outer arc counter-clockwise (free), cut end (free), inner arc back (bonded), cut end (free).
  const std::vector<double> outer = ArcAngles(ro, from_rad, to_rad, chord_m);
  const std::vector<double> inner = ArcAngles(inner_radius_m, from_rad, to_rad, chord_m);
  for (double t : outer) {
    p.vertices_m.emplace_back(ro * std::cos(t), ro * std::sin(t));
    p.edge_kinds.push_back(ProfileEdgeKind::kFree);
  }
  for (size_t i = inner.size(); i-- > 0;) {
    p.vertices_m.emplace_back(inner_radius_m * std::cos(inner[i]), inner_radius_m * std::sin(inner[i]));
    p.edge_kinds.push_back(i > 0 ? ProfileEdgeKind::kBonded : ProfileEdgeKind::kFree);
  }
  return p;
}

RubberProfile UserProfile(const std::vector<Eigen::Vector2d>& vertices_m, const std::string& key,
                          bool (*on_steel)(const Eigen::Vector2d&, const void*), const void* context) {
  ValidateSimplePolygon(vertices_m, key);
  RubberProfile p;
  p.vertices_m = vertices_m;
  if (SignedArea(p.vertices_m) < 0.0) std::reverse(p.vertices_m.begin(), p.vertices_m.end());
  const size_t n = p.vertices_m.size();
  bool any_bonded = false;
  for (size_t i = 0; i < n; ++i) {
    const bool bonded = on_steel(p.vertices_m[i], context) && on_steel(p.vertices_m[(i + 1) % n], context);
    p.edge_kinds.push_back(bonded ? ProfileEdgeKind::kBonded : ProfileEdgeKind::kFree);
    any_bonded = any_bonded || bonded;
  }
  if (!any_bonded) throw InputError(key + ": no edge of the profile lies on the steel part it is bonded to");
  return p;
}

}  // namespace simchair
