// A rubber block for the 3-D segment model's tests: a quarter block (the
// section's symmetry x = 0 and the segment's symmetry z = 0) of half width
// W, thickness H and half length L, bonded at y = 0, swept straight, pressed
// at (0, H, 0) by a rigid sphere or capsule along -y; sizes graded from h_c
// at the contact to h.
#pragma once

#include "fe/segment_rubber_contact_model.h"

namespace simchair::testing {

struct SegmentBlock {
  double half_width_m = 0.01, thickness_m = 0.01, half_length_m = 0.01;
  double element_size_m = 0.005, contact_size_m = 0.0025, contact_radius_m = 0.003, grading = 0.3;
  double head_radius_m = 0.01, head_length_m = 0.0, depth_m = 5e-4, friction = 0.0;
  double shear_modulus_Pa = 1e6, bulk_to_shear = 1000.0;
  EndFaceSupport end_face = EndFaceSupport::kFree;
  double penalty_factor = 1000.0;   // eps_N = this x mu / h_c, as the rubber stage's
};

inline SegmentRubberProblem MakeSegmentBlock(const SegmentBlock& b) {
  MeshSizing s;
  s.element_size_m = b.element_size_m;
  s.contact_element_size_m = b.contact_size_m;
  s.contact_centre_m = Eigen::Vector2d(0.0, b.thickness_m);
  s.contact_radius_m = b.contact_radius_m;
  s.grading = b.grading;
  const TriangleMesh6 section = MeshRubberSection(RectangularInsertHalfProfile(b.half_width_m, b.thickness_m), s);
  SegmentSweep w;
  w.half_length_m = b.half_length_m;
  w.layer_size_m = b.element_size_m;
  w.contact_layer_size_m = b.contact_size_m;
  w.contact_length_m = b.head_length_m > 0.0 ? 0.5 * b.head_length_m + b.contact_radius_m : b.contact_radius_m;
  w.grading = b.grading;
  SegmentRubberProblem p;
  p.mesh = SweepSection(section, w);
  const double mu = b.shear_modulus_Pa;
  p.material = HyperelasticMaterial{0.5 * mu, 0.0, b.bulk_to_shear * mu};
  SegmentHeadLoading head;
  head.head.radius_m = b.head_radius_m;
  head.head.length_m = b.head_length_m;
  head.head.axis = Eigen::Vector3d::UnitZ();
  head.start_centre_m = Eigen::Vector3d(0.0, b.thickness_m + b.head_radius_m, 0.0);
  head.end_centre_m = head.start_centre_m - Eigen::Vector3d(0.0, b.depth_m, 0.0);
  head.contact.normal_penalty_Pa_per_m = b.penalty_factor * mu / b.contact_size_m;
  head.contact.tangential_penalty_Pa_per_m = 0.1 * head.contact.normal_penalty_Pa_per_m;
  head.contact.friction = b.friction;
  head.contact.smoothing_Pa = 1e-4 * mu;
  head.penetration_tolerance_m = 2e-3 * b.contact_size_m;
  head.max_augmentations = 4;
  ApplySegmentFaceKinds(&p, &head, b.end_face);
  p.head = head;
  return p;
}

}  // namespace simchair::testing
