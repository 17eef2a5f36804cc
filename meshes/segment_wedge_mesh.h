// The hold-down insert's 3-D segment (paper, hold-down ring: "a 5-degree
// rubber segment is modeled, taking advantage of its symmetry", Fig. 8): the
// 2-D section mesh (rubber_section_mesh.h) swept along the ring's arc at the
// insert's radius, from the symmetry plane through the head's centre (s = 0)
// to the segment's free end face (s = half the segment's arc), in layers that
// are fine at the head and grow away from it, as 15-node quadratic wedges.
//
// Why 15-node (serendipity) wedges rather than 18-node: the same quadratic
// displacement on every edge and face boundary, 20-25 % fewer nodes, and it is
// CalculiX's C3D15 (the peer runs the same mesh); with one pressure per
// element (mean dilatation, fe/solid_element.h) the element has far fewer
// volume constraints than modes, so neither locks.
//
// Section axes (x across the insert, y along its normal away from the steel);
// 3-D axes: X, Y the section's at the symmetry plane, Z along the arc there.
// The sweep turns the section about an axis in its plane: along the unit
// d (axis_direction), at distance R (the signed radius) from the reference
// point o on the side -m, m = (-d_y, d_x). A section point p has the radius
// rho = R + m . (p - o) and the coordinate a = d . (p - o) along the axis;
// at arc length s (at the reference point, angle s / R) it is at
//   (X, Y) = o + a d + (rho cos(s / R) - R) m,  Z = rho sin(s / R)
// (R > 0: the rubber on the side away from the axis; R < 0 towards it; R = 0:
// a straight prism, Z = s). The default, d = x and o = 0, is the axis parallel
// to X through (Y, Z) = (-R, 0); the hold-down insert on the ring is swept
// about the wheel's axis, oblique to its section (the stage's
// HoldDownInsertSetup). Volume by Pappus: V = (L / R) A rho_c (L the arc length
// at o, A and rho_c the section's area and centroid radius), V = L A for a prism.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "meshes/rubber_section_mesh.h"

namespace simchair {

// Layer thickness (arc length at y = 0) h(s) = contact_size within
// contact_length of s = 0, growing by `grading` per unit distance beyond it,
// at most element_size; the layers then scaled to end at half_length exactly.
struct SegmentSweep {
  double radius_m = 0.0;                 // R, signed (0: straight)
  double half_length_m = 0.0;            // arc length at the reference point, symmetry plane to end face
  double layer_size_m = 0.0;             // element_size
  double contact_layer_size_m = 0.0;     // at the head
  double contact_length_m = 0.0;         // fine zone from s = 0
  double grading = 0.3;
  Eigen::Vector2d axis_direction = Eigen::Vector2d::UnitX();   // d, unit, in the section plane
  Eigen::Vector2d reference_point_m = Eigen::Vector2d::Zero();  // o, at radius R
  // The axis's m = (-d_y, d_x) and a point on the axis, o - R m (3-D, Z = 0).
  Eigen::Vector2d RadialDirection() const { return Eigen::Vector2d(-axis_direction.y(), axis_direction.x()); }
  Eigen::Vector3d AxisPoint_m() const;
};

enum class SegmentFaceKind {
  kBonded,             // on the steel (the section's bonded edges swept)
  kSectionSymmetry,    // the section's own symmetry line x = 0, swept (X = 0)
  kSegmentSymmetry,    // s = 0, the plane through the head's centre normal to the ring
  kEndFace,            // s = half_length, the segment's free end face
  kFree,               // the free surface the head presses (contact candidates)
};

// A boundary face, outward normal by the right-hand rule of its corners:
// 8-node quad (corners 0-3, mid-sides 01 12 23 30) or 6-node triangle
// (corners 0-2, mid-sides 01 12 20; nodes 6, 7 unused = -1).
struct SegmentFace {
  std::array<int, 8> nodes{};
  int node_count = 8;
  SegmentFaceKind kind = SegmentFaceKind::kFree;
  int element = -1;
};

struct WedgeMeshQuality {
  double min_section_angle_deg = 0.0;    // of the section's triangles (as for 2-D)
  double max_aspect_ratio = 0.0;         // longest / shortest corner edge of an element
  double min_scaled_jacobian = 0.0;      // at the corners: (e1 x e2) . e3 / (|e1| |e2| |e3|), 1 for a right prism
};

struct WedgeMesh15 {
  std::vector<Eigen::Vector3d> nodes_m;
  // VTK_QUADRATIC_WEDGE / C3D15 order: corners 0 1 2 (layer k, ccw in x-y),
  // 3 4 5 (layer k + 1), mid-sides 01 12 20, 34 45 53, then 03 14 25.
  std::vector<std::array<int, 15>> wedges;
  std::vector<SegmentFace> faces;
  std::vector<double> layer_s_m;         // layer planes, arc length at the reference point (0 .. half_length)
  double radius_m = 0.0;
  double Volume_m3() const;              // of the straight-sided-in-section, exactly swept wedges (Gauss)
  WedgeMeshQuality Quality(double min_section_angle_deg) const;
};

// Where the section point p is at arc length s of the sweep.
Eigen::Vector3d SweptPoint(const Eigen::Vector2d& p, double s, const SegmentSweep& sweep);
// The same about the default axis (parallel to X through (Y, Z) = (-R, 0)).
Eigen::Vector3d SweptPoint(double x, double y, double s, double radius_m);

// Throws InputError for a non-positive length or size, an axis direction not
// a unit vector, or |R| not beyond the section (rho / R <= 0 somewhere).
WedgeMesh15 SweepSection(const TriangleMesh6& section, const SegmentSweep& sweep);

}  // namespace simchair
