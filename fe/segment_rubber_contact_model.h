// The hold-down insert's 3-D segment (meshes/segment_wedge_mesh.h, 15-node
// wedges of solid_element.h) pressed by the rigid head (rigid_head.h,
// solid_contact.h), increment by increment with Newton-Raphson
// (nonlinear_solver.h) on the two-field (u, p) elements, augmented-Lagrangian
// updates and automatic cutback: the paper's 3-D FE model of the insert
// ("a 5-degree rubber segment ... taking advantage of its symmetry ...
// 3-D friction contact", Fig. 8), the second IndentationModel
// (indentation_model.h) beside the planar section's
// (planar_rubber_contact_model.h), whose load stepping, linear solvers
// (sparse_solvers.h) and kept tangent pattern it shares.
//
// Loading is one parameter s in [0, 1]: prescribed displacements s * u_D and
// the head's centre c_0 + s (c_1 - c_0). Forces are those of the model (one
// quarter or half of the insert by its symmetry planes); the caller doubles.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <utility>
#include <vector>

#include "fe/hyperelastic_material.h"
#include "fe/indentation_model.h"
#include "fe/nonlinear_solver.h"
#include "fe/planar_rubber_contact_model.h"
#include "fe/rigid_head.h"
#include "fe/solid_contact.h"
#include "fe/solid_element.h"
#include "fe/sparse_solvers.h"
#include "meshes/segment_wedge_mesh.h"

namespace simchair {

// Fixed steel beside the rubber (the base plane the bulging rubber rests
// on): frictionless, with the head's penalty and augmentation.
struct SegmentObstacle {
  RigidHead shape;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
};

struct SegmentHeadLoading {
  RigidHead head;
  Eigen::Vector3d start_centre_m = Eigen::Vector3d::Zero();   // s = 0, clear of the rubber
  Eigen::Vector3d end_centre_m = Eigen::Vector3d::Zero();     // s = 1 (a straight path)
  // rotation_rad != 0: the centre on the arc about the axis through pivot_m
  // along Z, A + R_Z(theta(s))(c_0 - A), theta(s) = asin(s sin(rotation_rad)),
  // the head turning with it (the grip
  // rotated about A by phi, the paper's loading; IndenterLoading likewise);
  // end_centre_m is then not used. A capsule head must lie along Z.
  Eigen::Vector3d pivot_m = Eigen::Vector3d::Zero();
  double rotation_rad = 0.0;
  std::vector<int> contact_faces;                             // into mesh.faces (8-node)
  ContactParameters contact;
  int max_augmentations = 10;
  double penetration_tolerance_m = 0.0;
  std::vector<SegmentObstacle> obstacles;                     // on the same faces
};

struct SegmentRubberProblem {
  WedgeMesh15 mesh;
  HyperelasticMaterial material;
  std::vector<std::pair<int, double>> prescribed;   // (dof = 3 node + component, value at s = 1)
  std::optional<SegmentHeadLoading> head;
  NewtonOptions newton;
  double min_step = 1e-4;                           // smallest cut-back step in s
};

// kSymmetry: the end face held in its plane too (a straight prism only; with
// a head as long as the segment, the plane-strain limit).
enum class EndFaceSupport { kFree, kSymmetry };

// Supports and contact candidates from the face tags: bonded faces fixed,
// the symmetry planes X = 0 and Z = 0 held normal to themselves, free faces
// the head's contact faces. Throws InputError for kSymmetry on a curved sweep.
void ApplySegmentFaceKinds(SegmentRubberProblem* problem, SegmentHeadLoading* head, EndFaceSupport end_face);

class SegmentRubberContactModel final : public IndentationModel {
 public:
  // Throws InputError for an inverted element or a head starting inside the rubber.
  explicit SegmentRubberContactModel(SegmentRubberProblem problem);

  IncrementReport AdvanceTo(double target, const Log& log) override;
  bool TryAdvanceTo(double target, IncrementReport* report, const Log& log) override;

  double load_factor() const override { return load_factor_; }
  const Eigen::VectorXd& displacement() const { return u_; }   // 3 per node
  Eigen::Vector3d HeadCentre() const { return PoseAt(load_factor_).centre_m; }
  Eigen::Vector3d IndenterForce_N() const override;           // of the model (its symmetric part)
  // Across `approach` in the section plane (X): the contact zone's chord at
  // the symmetry plane's side, doubled when `mirrored` (about X = 0).
  double ContactWidth_m(const Eigen::Vector3d& approach, bool mirrored) const override;
  std::vector<SurfacePointState> ContactStates() const;
  const std::vector<SurfacePoint>& contact_points() const { return contact_points_; }
  VtkUnstructuredGrid DeformedGrid() const override;
  ElementDistortion MostDistortedElement() const override;
  double Volume() const override;
  double ReferenceVolume() const override;
  int elements() const override { return static_cast<int>(elements_.size()); }
  int dimension() const override { return 3; }
  int dofs() const { return static_cast<int>(free_dofs_.size()); }
  const SegmentRubberProblem& problem() const { return problem_; }

  // Residual and tangent (condensed elements) over all DOFs, for the tests.
  bool EvaluateFull(const Eigen::VectorXd& u, double s, Eigen::VectorXd* residual,
                    Eigen::SparseMatrix<double>* tangent) const;

 private:
  class IncrementSystem;
  bool SolveAt(double s, IncrementReport* report, const Log& log);
  Eigen::VectorXd Predict(IncrementSystem& system, double s) const;
  bool SolveAugmented(IncrementSystem& system, double s, Eigen::VectorXd* x, IncrementReport* report,
                      const Log& log);
  double MaxPenetration_m(const Eigen::VectorXd& u, const HeadPose& pose) const;
  void Commit(double s, const Eigen::VectorXd& x);
  Eigen::VectorXd TangentPredictor(double s) const;
  HeadPose PoseAt(double s) const;

  SegmentRubberProblem problem_;
  std::vector<Wedge15ReferenceData> elements_;
  std::vector<SurfacePoint> contact_points_;
  std::vector<std::vector<SurfacePoint>> obstacle_points_;
  std::vector<int> free_dofs_;
  std::vector<int> global_to_free_;
  Eigen::VectorXd u_;
  Eigen::VectorXd pressures_Pa_;
  Eigen::VectorXd previous_pressures_Pa_;
  double load_factor_ = 0.0;
  Eigen::VectorXd previous_u_;
  double previous_load_factor_ = 0.0;
  bool has_previous_ = false;
  SparseDirectSolver linear_solver_;
  mutable rubber_contact::TangentPattern tangent_pattern_;
};

}  // namespace simchair
