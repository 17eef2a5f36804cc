#include "fe/segment_problem.h"

#include "core/error.h"

namespace simchair {
namespace {

Eigen::Vector3d InSection(const Eigen::Vector2d& x) { return Eigen::Vector3d(x.x(), x.y(), 0.0); }

// The section's flat steel swept: the same plane for a straight segment; for
// R > 0 the base plane y = b (normal +y) becomes the cylinder of radius R + b
// about the sweep axis, the rubber outside it (a capsule along X, long
// enough to have no ends near the segment).
SegmentObstacle SweptObstacle(const RigidObstacle& ob, double R) {
  SegmentObstacle o3;
  if (R == 0.0) {
    o3.shape.shape = RigidHead::Shape::kFlat;
    o3.shape.face_normal = InSection(ob.shape.face_normal);
    o3.centre_m = InSection(ob.centre_m);
    return o3;
  }
  if (!(R > 0.0) || (ob.shape.face_normal - Eigen::Vector2d(0.0, 1.0)).norm() > 1e-12)
    throw InputError("rubber segment model: a curved segment's steel is the base plane y = const facing +y, the "
                     "rubber on the side away from the sweep axis (radius > 0)");
  o3.shape.shape = RigidHead::Shape::kCapsule;
  o3.shape.radius_m = R + ob.centre_m.y();
  o3.shape.length_m = 1e3 * R;
  o3.shape.axis = Eigen::Vector3d::UnitX();
  o3.centre_m = Eigen::Vector3d(ob.centre_m.x(), -R, 0.0);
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
    head.obstacles.push_back(SweptObstacle(ob, o.sweep.radius_m));
  }
  ApplySegmentFaceKinds(&p, &head, o.end_face);
  p.head = head;
  return p;
}

}  // namespace simchair
