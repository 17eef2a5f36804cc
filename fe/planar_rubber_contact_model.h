// A rubber cross-section (6-node triangles, large_strain_element.h) pressed by a
// rigid indenter (rigid_indenter.h, frictional_contact.h) or loaded by
// prescribed displacements and dead nodal forces, solved increment by increment
// with Newton-Raphson (nonlinear_solver.h) and automatic cutback. This is the
// 2-D nonlinear FE model of the paper's hold-down ring insert (Fig. 8) and
// guide-ring cushion (Fig. 14): planar (plane strain or axisymmetric), one of
// the indentation models of fe/indentation_model.h.
//
// Loading is one parameter s in [0, 1]: prescribed displacements s * u_D,
// external forces s * f, indenter centre c_0 + s (c_1 - c_0), or the arc
// about a pivot A through c_0, turning by s theta (IndenterLoading).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <utility>
#include <vector>

#include "core/log.h"
#include "core/vtk_writer.h"
#include "fe/frictional_contact.h"
#include "fe/hyperelastic_material.h"
#include "fe/indentation_model.h"
#include "fe/large_strain_element.h"
#include "fe/nonlinear_solver.h"
#include "fe/rigid_indenter.h"
#include "fe/sparse_solvers.h"
#include "meshes/rubber_section_mesh.h"

namespace simchair {

// Fixed steel beside the rubber that the bulging rubber must not enter (the
// insert's steel base plane either side of the insert): frictionless contact
// with the indenter's normal penalty and augmentation.
struct RigidObstacle {
  RigidIndenter shape;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
};

struct IndenterLoading {
  RigidIndenter indenter;
  Eigen::Vector2d start_centre_m = Eigen::Vector2d::Zero();   // s = 0, must not touch the rubber
  Eigen::Vector2d end_centre_m = Eigen::Vector2d::Zero();     // s = 1 (a straight path)
  // rotation_rad != 0: the centre on the arc about pivot_m through
  // start_centre_m, A + R(theta(s))(c_0 - A), the circle turning with it by
  // theta(s) = asin(s sin(rotation_rad)) (the advance along the arc's start
  // tangent in proportion to s, as the straight path's; |rotation| < 90 deg) (the
  // hanger head on the grip rotated about A by phi, as the paper's 3-D model
  // loads it: "connected to a very stiff beam mounted at the theoretical point
  // of rotation A"); end_centre_m is then not used.
  Eigen::Vector2d pivot_m = Eigen::Vector2d::Zero();
  double rotation_rad = 0.0;
  std::vector<int> contact_edges;                             // indices into mesh.boundary
  ContactParameters contact;
  int max_augmentations = 10;                                 // augmented-Lagrangian updates per increment
  double penetration_tolerance_m = 0.0;                       // stop augmenting below this
  std::vector<RigidObstacle> obstacles;                       // on the same contact edges
};

struct RubberContactProblem {
  TriangleMesh6 mesh;
  HyperelasticMaterial material;
  PlanarKinematics kinematics = PlanarKinematics::kPlaneStrain;
  std::vector<std::pair<int, double>> prescribed;   // (dof = 2 node + component, value at s = 1)
  Eigen::VectorXd external_force;                   // at s = 1 (2 per node) or empty
  std::optional<IndenterLoading> indenter;
  NewtonOptions newton;
  // Newton on the two-field (u, p) elements (T6MixedInternalForce) rather than
  // on the condensed displacement form: the same solution, far fewer
  // iterations for nearly incompressible rubber. false only to compare.
  bool mixed_pressure = true;
  double min_step = 1e-4;                           // smallest cut-back step in s
};

// The supports and contact candidates of a meshed profile (problem->mesh):
// bonded edges fixed in x and y, symmetry edges (the line x = 0) fixed in x,
// free edges the indenter's contact edges. A node on two supports is
// prescribed once.
void ApplyProfileEdgeKinds(RubberContactProblem* problem, IndenterLoading* indenter);

namespace rubber_contact {
// The tangent's sparsity pattern and where each element's and contact point's
// entry goes in it, kept from one assembly to the next of the same model (its
// blocks are always the same, zeros included): K's values are then summed in
// place, in the order setFromTriplets would sum them, without its sort.
struct TangentPattern {
  Eigen::SparseMatrix<double> K;   // the pattern (values: the last tangent)
  std::vector<int> slot;           // entry k of the assembly -> index into K's values
  std::vector<int> column;         // its column (with K's row index, the check that the pattern holds)
};
}  // namespace rubber_contact

class PlanarRubberContactModel final : public IndentationModel {
 public:
  // Throws InputError for an inverted element or an indenter that starts
  // inside the rubber (names the node).
  explicit PlanarRubberContactModel(RubberContactProblem problem);

  IncrementReport AdvanceTo(double target, const Log& log) override;
  bool TryAdvanceTo(double target, IncrementReport* report, const Log& log) override;

  // Output of the current converged state.
  double load_factor() const override { return load_factor_; }
  const Eigen::VectorXd& displacement() const { return u_; }   // 2 per node
  Eigen::Vector2d IndenterCentre() const;
  Eigen::Vector3d IndenterForce_N() const override;   // z = 0 (per m or total, axisym)
  double ContactWidth_m(const Eigen::Vector3d& approach, bool mirrored) const override;
  Eigen::VectorXd ReactionForces() const;    // internal force - external, per DOF (nonzero at prescribed DOFs)
  std::vector<ContactPointState> ContactStates() const;
  VtkUnstructuredGrid DeformedGrid() const override;  // von Mises and pressure per cell, displacement per point
  double Volume() const override;                     // current volume (area per m, or volume)
  double ReferenceVolume() const override;
  // The in-plane principal stretches; position z = 0.
  ElementDistortion MostDistortedElement() const override;
  int elements() const override { return static_cast<int>(elements_.size()); }
  int dimension() const override { return 2; }
  const RubberContactProblem& problem() const { return problem_; }

  // Global residual and tangent at displacement u and load factor s over all
  // DOFs (for the tests: finite differences, quadratic rate). False: inverted.
  bool EvaluateFull(const Eigen::VectorXd& u, double s, Eigen::VectorXd* residual,
                    Eigen::SparseMatrix<double>* tangent) const;

 private:
  class IncrementSystem;
  // One increment to load factor s: predictor, Newton with augmentations,
  // commit. False (state unchanged): Newton did not converge.
  bool SolveAt(double s, IncrementReport* report, const Log& log);
  Eigen::VectorXd Predict(IncrementSystem& system, double s) const;
  // False: a Newton solve (the penalty one or an augmentation) failed; the
  // contact history may be changed (SolveAt restores it).
  bool SolveAugmented(IncrementSystem& system, double s, Eigen::VectorXd* x, IncrementReport* report,
                      const Log& log);
  // Largest penetration of the points in contact at displacement u.
  double MaxPenetration_m(const Eigen::VectorXd& u, const IndenterPose& pose) const;
  void Commit(double s, const Eigen::VectorXd& x);
  Eigen::VectorXd TangentPredictor(double s) const;
  IndenterPose PoseAt(double s) const;

  RubberContactProblem problem_;
  std::vector<T6ReferenceData> elements_;
  std::vector<ContactPoint> contact_points_;
  std::vector<std::vector<ContactPoint>> obstacle_points_;   // per problem_.indenter->obstacles
  std::vector<int> free_dofs_;        // free dof -> global
  std::vector<int> global_to_free_;   // global -> free index or -1
  Eigen::VectorXd u_;
  bool mixed_ = false;                 // two-field Newton (problem_.mixed_pressure, mean-dilatation elements)
  Eigen::VectorXd pressures_Pa_;       // element pressures p_e of the converged state (mixed_)
  Eigen::VectorXd previous_pressures_Pa_;
  double load_factor_ = 0.0;
  Eigen::VectorXd previous_u_;        // the converged state before, for the secant predictor
  double previous_load_factor_ = 0.0;
  bool has_previous_ = false;
  // The Newton solves' linear solver, kept over the increments: the tangent's
  // pattern is the same in every one (the contact points add their blocks,
  // zeros included), so it is analysed once per model.
  SparseDirectSolver linear_solver_;
  mutable rubber_contact::TangentPattern tangent_pattern_;   // of the Newton tangent (an assembly cache)
};

}  // namespace simchair
