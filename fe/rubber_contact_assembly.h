// Internal to fe: the global residual R(u, s) and tangent K of the rubber
// contact model (planar_rubber_contact_model.h): the T6 elements' internal forces,
// the indenter's contact points, the external forces s f; and the contact
// points' current positions and tractions for the augmentation and the
// output. The paper's 2-D FE model of the hold-down insert (Fig. 8) and the
// guide-ring cushion (Fig. 14).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "fe/frictional_contact.h"
#include "fe/large_strain_element.h"
#include "fe/planar_rubber_contact_model.h"

namespace simchair::rubber_contact {

T6Coordinates ElementCoordinates(const TriangleMesh6& mesh, const std::array<int, 6>& t);
T6Vector ElementDisplacement(const Eigen::VectorXd& u, const std::array<int, 6>& t);

// The contact points of the fixed obstacles (IndenterLoading::obstacles), one
// vector per obstacle; frictionless.
using ObstaclePoints = std::vector<std::vector<ContactPoint>>;

// What is assembled: the problem, its elements' reference data and its
// contact points with their history (read, not changed).
struct AssemblyModel {
  const RubberContactProblem& problem;
  const std::vector<T6ReferenceData>& elements;
  const std::vector<ContactPoint>& points;
  const ObstaclePoints& obstacle_points;
};

// How: `map` sends a global DOF to its row/column or -1 (dropped; null:
// every DOF in place, n_rows = u.size()). With `pressures_Pa` (one per
// element) the elements are two-field (u, p) (T6MixedInternalForce): the
// residual gets elements.size() more rows after the n_rows displacement rows,
// mu r_p,e (in force units, so that the merit function of the line search
// weighs them like forces), and K is the tangent with the pressures condensed
// out element by element, K_uu + (K / V_e) g_e g_e^T.
struct AssemblyOptions {
  const std::vector<int>* map = nullptr;
  Eigen::Index n_rows = 0;
  const Eigen::VectorXd* pressures_Pa = nullptr;
};

// Into what: R (required), K (null: residual only), the elements' g_e =
// dv_e/du with K (two-field; for PlanarRubberContactModel::IncrementSystem's
// ReducedResidual and RecoverStep), and the tangent's kept pattern.
struct AssemblyOutput {
  Eigen::VectorXd* residual = nullptr;
  Eigen::SparseMatrix<double>* tangent = nullptr;
  std::vector<T6Vector>* g = nullptr;
  TangentPattern* pattern = nullptr;
};

// K from the triplets through the kept pattern, or (first call, or the
// pattern changed) by setFromTriplets, recording it (also the 3-D segment
// model's assembly, segment_contact_assembly.h).
void TangentFromTriplets(const std::vector<Eigen::Triplet<double>>& triplets, Eigen::Index n_rows,
                         TangentPattern* pattern, Eigen::SparseMatrix<double>* K);

// Assembles R(u, s) and (optionally) K: the T6 elements, the indenter's
// contact points at `pose`, the obstacles' and the external forces s f.
// False: an element is inverted.
bool Assemble(const AssemblyModel& model, const IndenterPose& pose, const Eigen::VectorXd& u, double s,
              const AssemblyOptions& options, const AssemblyOutput& out);

// x_p = sum_i N_i (X_i + u_i): where a contact point is at displacement u.
inline Eigen::Vector2d ContactPointPosition(const TriangleMesh6& mesh, const ContactPoint& cp,
                                            const Eigen::VectorXd& u) {
  Eigen::Vector2d xp = Eigen::Vector2d::Zero();
  for (int i = 0; i < 3; ++i) xp += cp.N[i] * (mesh.nodes_m[cp.nodes[i]] + u.segment<2>(2 * cp.nodes[i]));
  return xp;
}

// Calls f(cp, x_p, state) for every contact point in order, with its
// position at displacement u and its traction state against the indenter at
// `pose` (the history of cp as it is before f sees it). p.indenter must be set.
template <typename Points, typename F>
void ForEachContactState(const RubberContactProblem& p, Points& points, const Eigen::VectorXd& u,
                         const IndenterPose& pose, F&& f) {
  for (auto& cp : points) {
    const Eigen::Vector2d xp = ContactPointPosition(p.mesh, cp, u);
    ContactPointState state;
    ContactTraction<double>(cp, p.indenter->indenter, pose, p.indenter->contact, xp, &state);
    f(cp, xp, state);
  }
}

// The same for the obstacles' points: f(cp, state), frictionless.
template <typename Points, typename F>
void ForEachObstacleState(const RubberContactProblem& p, Points& points, const Eigen::VectorXd& u, F&& f) {
  for (size_t k = 0; k < points.size(); ++k) {
    const RigidObstacle& ob = p.indenter->obstacles[k];
    ContactParameters par = p.indenter->contact;
    par.friction = 0.0;
    for (auto& cp : points[k]) {
      ContactPointState state;
      ContactTraction<double>(cp, ob.shape, {ob.centre_m, 0.0}, par, ContactPointPosition(p.mesh, cp, u), &state);
      f(cp, state);
    }
  }
}

}  // namespace simchair::rubber_contact
