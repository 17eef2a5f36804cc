// The 3-D segment problem (segment_rubber_contact_model.h) of a planar
// hold-down insert problem (planar_rubber_contact_model.h, as the rubber
// stage builds it): its section mesh swept (meshes/segment_wedge_mesh.h), the
// same rubber, the circle of the head a sphere or capsule of the same radius
// (`head_length` its straight part along the ring, Z), the same contact
// controls, the flat obstacles the same planes, the same approach in the
// section plane. Paper: the 3-D model of the insert, Fig. 8.
#pragma once

#include "fe/planar_rubber_contact_model.h"
#include "fe/segment_rubber_contact_model.h"
#include "meshes/segment_wedge_mesh.h"

namespace simchair {

struct SegmentOptions {
  SegmentSweep sweep;                  // layer sizes: those of the section's mesh unless set
  double head_length_m = 0.0;          // 0: sphere
  EndFaceSupport end_face = EndFaceSupport::kFree;
};

// Throws InputError when the planar problem has no circular indenter or an
// obstacle that is not flat, or for a bad sweep.
SegmentRubberProblem SegmentProblemFromSection(const RubberContactProblem& planar, const SegmentOptions& options);

}  // namespace simchair
