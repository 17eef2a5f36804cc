// The hold-down insert's 3-D segment (fe/segment_rubber_contact_model.h,
// paper Fig. 8) as a CalculiX 2.20 input deck on the SAME mesh, so that `ccx`
// checks the 3-D force curve independently (docs/rubber-model.md, "CalculiX
// peer of the 3-D segment"); the 3-D counterpart of calculix_rubber_model.h:
//
//  - rubber: every 15-node wedge as C3D15 (our node order is ccx's: corners
//    0 1 2 / 3 4 5, mid-sides 01 12 20, 34 45 53, 03 14 25); full
//    integration, no mean-dilatation or hybrid remedy; *HYPERELASTIC NEO HOOKE
//    or MOONEY-RIVLIN with D1 = 2/K (the energy of hyperelastic_material.h);
//  - supports: every prescribed DOF of the problem (bonded face, the symmetry
//    planes X = 0 and Z = 0) as a zero *BOUNDARY;
//  - head (a sphere, head_length = 0): a thin spherical cap of 20-node bricks
//    C3D20R (reduced integration: every node is driven, so its stiffness does
//    not matter; 8 points instead of 27 saved 8 % of ccx's time) facing the rubber (a gnomonic grid about the approach direction,
//    mid-side nodes on the sphere, bricks of the contact faces' smallest edge,
//    only over the angles where the rubber's contact faces are, two bricks
//    beyond the symmetry planes); EVERY node of it is driven by *BOUNDARY
//    (the centre's path c_0 -> c_1 ramped over the step), so it is exactly
//    rigid and the rubber's force on it is minus the total of their RF;
//  - contact: *CONTACT PAIR, TYPE=SURFACE TO SURFACE, slave = the rubber's
//    free faces (the head's contact faces of the problem, C3D15 faces 3-5),
//    master = the cap's outer face (C3D20R face 2); linear penalty
//    PRESSURE-OVERCLOSURE=LINEAR with the problem's own normal penalty
//    (pure penalty: ccx has no augmentation); optional *FRICTION with the
//    problem's mu and its tangential penalty as the stick slope;
//  - *STEP, NLGEOM, *STATIC, the largest increment 1/(substeps n), forces
//    printed at every converged increment and resampled at i/n.
// The flat steel beside the insert (the problem's obstacles) is not written:
// at the peer's depths the bulging rubber does not reach it (the test checks).
//
// Nodes are numbered from 1 in mesh order, the head's after the rubber's.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "fe/segment_rubber_contact_model.h"

namespace simchair {

struct CalculixSegmentOptions {
  int increments = 10;               // n: output points i/n of the step
  int substeps = 2;                  // ccx increments per output interval at least
  bool friction = false;             // *FRICTION with the problem's mu (if > 0)
  double cap_half_angle_deg = 60.0;  // the cap spans at most this either side of the approach, both ways
};

// Throws InputError when the problem has no spherical head (capsule of length
// 0) or the options are bad.
std::string CalculixSegmentInput(const SegmentRubberProblem& problem, const CalculixSegmentOptions& options);

// The force of the rubber on the head (of the model: its quarter of the
// insert, model axes) per ccx time point.
struct CalculixSegmentCurve {
  std::vector<double> time;             // ccx step time in (0, 1]
  std::vector<Eigen::Vector3d> force_N;
};

// Parses the "total force ... for set HEAD" blocks of a .dat text. Throws
// SolverError when there is none or a value does not parse.
CalculixSegmentCurve ParseCalculixSegment(std::string_view dat_text);

// Writes the deck, runs ccx in work_dir and returns the forces at i/n (the
// local quadratic through ccx's three nearest increments, (0, 0) included).
// Throws SolverError when ccx fails or stops early; the message says how far
// it came.
CalculixSegmentCurve RunCalculixSegment(const SegmentRubberProblem& problem, const CalculixSegmentOptions& options,
                                        const std::string& work_dir);

}  // namespace simchair
