#include "fe/segment_problem.h"

#include "core/error.h"

namespace simchair {
namespace {

Eigen::Vector3d InSection(const Eigen::Vector2d& x) { return Eigen::Vector3d(x.x(), x.y(), 0.0); }

// The section's flat steel swept: the same plane for a straight segment; on
// a curved one the section's line turned about the sweep's axis (a cone, a
// cylinder when the line is parallel to the axis). The steel's side of the
// line, (p - c) . n < 0, in the axis's coordinates p - o = a d + (rho - R) m:
// phi = (d . n) a + (m . n) rho + (o - c) . n - R (m . n).
SegmentObstacle SweptObstacle(const RigidObstacle& ob, const SegmentSweep& sweep) {
  SegmentObstacle o3;
  const Eigen::Vector2d& n = ob.shape.face_normal;
  if (sweep.radius_m == 0.0) {
    o3.shape.shape = RigidHead::Shape::kFlat;
    o3.shape.face_normal = InSection(n);
    o3.centre_m = InSection(ob.centre_m);
    return o3;
  }
  const Eigen::Vector2d& d = sweep.axis_direction;
  const Eigen::Vector2d m = sweep.RadialDirection();
  o3.shape.shape = RigidHead::Shape::kRevolvedLine;
  o3.shape.axis = InSection(d);
  o3.shape.meridian_normal = Eigen::Vector2d(d.dot(n), m.dot(n));
  o3.shape.offset_m = (sweep.reference_point_m - ob.centre_m).dot(n) - sweep.radius_m * m.dot(n);
  o3.centre_m = sweep.AxisPoint_m();
  return o3;
}

}  // namespace

SegmentRubberProblem SegmentProblemFromSection(const RubberContactProblem& planar, const SegmentOptions& o) {
  if (!planar.indenter || planar.indenter->indenter.shape != RigidIndenter::Shape::kCircle)
    throw InputError("rubber segment model: the section's indenter must be a circle (the head's section)");
  if (planar.kinematics != PlanarKinematics::kPlaneStrain)
    throw InputError("rubber segment model: the section must be a plane-strain section");
  const IndenterLoading& ind = *planar.indenter;
  SegmentRubberProblem p;
  p.mesh = SweepSection(planar.mesh, o.sweep);
  p.material = planar.material;
  p.newton = planar.newton;
  p.newton.absolute_tolerance = 0.0;   // from the 3-D model's own scales
  p.newton.increment_tolerance = 0.0;
  p.min_step = planar.min_step;
  SegmentHeadLoading head;
  head.head.shape = RigidHead::Shape::kCapsule;
  head.head.radius_m = ind.indenter.radius_m;
  head.head.length_m = o.head_length_m;
  head.head.axis = Eigen::Vector3d::UnitZ();
  head.start_centre_m = InSection(ind.start_centre_m);
  head.end_centre_m = InSection(ind.end_centre_m);
  head.pivot_m = InSection(ind.pivot_m);   // the section's rotation about z is the segment's about Z
  head.rotation_rad = ind.rotation_rad;
  head.contact = ind.contact;
  head.max_augmentations = ind.max_augmentations;
  head.penetration_tolerance_m = ind.penetration_tolerance_m;
  for (const RigidObstacle& ob : ind.obstacles) {
    if (ob.shape.shape != RigidIndenter::Shape::kFlat)
      throw InputError("rubber segment model: only flat obstacles (the steel's planes) have a 3-D form");
    head.obstacles.push_back(SweptObstacle(ob, o.sweep));
  }
  ApplySegmentFaceKinds(&p, &head, o.end_face);
  p.head = head;
  return p;
}

}  // namespace simchair
