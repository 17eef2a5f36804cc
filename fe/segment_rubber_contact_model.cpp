#include "fe/segment_rubber_contact_model.h"
#include "fe/increment_control.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "fe/segment_contact_assembly.h"
#include "fe/sparse_solvers.h"

namespace simchair {

using segment_contact::Assemble;
using segment_contact::ForEachHeadState;
using segment_contact::ForEachObstacleState;

// The equilibrium of one load factor: x = [free displacements; q_e = p_e / mu],
// the two-field elements (as the planar model's IncrementSystem).
class SegmentRubberContactModel::IncrementSystem : public NonlinearSystem {
 public:
  IncrementSystem(const SegmentRubberContactModel& m, double s)
      : m_(m), s_(s), u_(m.u_), pressures_Pa_(m.pressures_Pa_), n_free_(static_cast<Eigen::Index>(m.free_dofs_.size())) {
    for (const auto& [dof, value] : m.problem_.prescribed) u_(dof) = s * value;
  }
  Eigen::Index size() const { return n_free_ + pressures_Pa_.size(); }
  bool Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* r, Eigen::SparseMatrix<double>* K) override {
    for (Eigen::Index i = 0; i < n_free_; ++i) u_(m_.free_dofs_[i]) = x(i);
    pressures_Pa_ = m_.problem_.material.ShearModulus_Pa() * x.tail(pressures_Pa_.size());
    return Assemble({m_.problem_, m_.elements_, m_.contact_points_, m_.obstacle_points_}, m_.PoseAt(s_), u_,
                    {&m_.global_to_free_, n_free_, &pressures_Pa_}, {r, K, &g_, &m_.tangent_pattern_});
  }
  bool JacobianIsSymmetric() const override {
    return !m_.problem_.head || m_.problem_.head->contact.friction == 0.0;
  }
  // Static condensation of the element pressures (see Assemble): from the
  // pressure rows mu g^T du - (mu^2 V / K) dq = -r_q,
  //   dq = K / (mu^2 V) (r_q + mu g^T du),
  // and the displacement rows become (K_uu + K/V g g^T) du = -(r_u + K / (mu V) g r_q).
  Eigen::VectorXd ReducedResidual(const Eigen::VectorXd& r) const override {
    Eigen::VectorXd reduced = r.head(n_free_);
    const double mu = m_.problem_.material.ShearModulus_Pa(), K = m_.problem_.material.bulk_modulus_Pa;
    for (size_t e = 0; e < g_.size(); ++e) {
      const double c = K / (mu * m_.elements_[e].volume) * r(n_free_ + static_cast<Eigen::Index>(e));
      const auto& t = m_.problem_.mesh.wedges[e];
      for (int a = 0; a < 15; ++a)
        for (int i = 0; i < 3; ++i) {
          const int row = m_.global_to_free_[3 * t[a] + i];
          if (row >= 0) reduced(row) += c * g_[e](3 * a + i);
        }
    }
    return reduced;
  }
  Eigen::VectorXd RecoverStep(const Eigen::VectorXd& r, const Eigen::VectorXd& du) const override {
    Eigen::VectorXd dx(size());
    dx.head(n_free_) = du;
    const double mu = m_.problem_.material.ShearModulus_Pa(), K = m_.problem_.material.bulk_modulus_Pa;
    for (size_t e = 0; e < g_.size(); ++e) {
      const auto& t = m_.problem_.mesh.wedges[e];
      double g_du = 0.0;
      for (int a = 0; a < 15; ++a)
        for (int i = 0; i < 3; ++i) {
          const int row = m_.global_to_free_[3 * t[a] + i];
          if (row >= 0) g_du += g_[e](3 * a + i) * du(row);
        }
      const Eigen::Index q = n_free_ + static_cast<Eigen::Index>(e);
      dx(q) = K / (mu * mu * m_.elements_[e].volume) * (r(q) + mu * g_du);
    }
    return dx;
  }
  Eigen::VectorXd State() const {
    Eigen::VectorXd x(size());
    for (Eigen::Index i = 0; i < n_free_; ++i) x(i) = u_(m_.free_dofs_[i]);
    x.tail(pressures_Pa_.size()) = pressures_Pa_ / m_.problem_.material.ShearModulus_Pa();
    return x;
  }
  const Eigen::VectorXd& full() const { return u_; }
  const Eigen::VectorXd& pressures_Pa() const { return pressures_Pa_; }

 private:
  const SegmentRubberContactModel& m_;
  double s_;
  Eigen::VectorXd u_;
  Eigen::VectorXd pressures_Pa_;
  Eigen::Index n_free_;
  std::vector<Wedge15Vector> g_;   // dv_e/du of the last tangent evaluation
};

SegmentRubberContactModel::SegmentRubberContactModel(SegmentRubberProblem problem) : problem_(std::move(problem)) {
  const auto& mesh = problem_.mesh;
  const int n_dofs = 3 * static_cast<int>(mesh.nodes_m.size());
  elements_.resize(mesh.wedges.size());
  for (size_t e = 0; e < mesh.wedges.size(); ++e) {
    Wedge15Coordinates X;
    for (int a = 0; a < 15; ++a) X.row(a) = mesh.nodes_m[mesh.wedges[e][a]].transpose();
    if (!MakeWedge15ReferenceData(X, &elements_[e]))
      throw InputError("rubber segment mesh: element " + std::to_string(e) + " is inverted or degenerate");
  }
  global_to_free_.assign(n_dofs, 0);
  for (const auto& [dof, value] : problem_.prescribed) {
    if (dof < 0 || dof >= n_dofs) throw InputError("rubber segment model: prescribed DOF out of range");
    global_to_free_[dof] = -1;
  }
  for (int g = 0; g < n_dofs; ++g) {
    if (global_to_free_[g] < 0) continue;
    global_to_free_[g] = static_cast<int>(free_dofs_.size());
    free_dofs_.push_back(g);
  }
  u_ = Eigen::VectorXd::Zero(n_dofs);
  linear_solver_.set_solid_mesh(true);
  pressures_Pa_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(elements_.size()));
  previous_pressures_Pa_ = pressures_Pa_;
  // Default tolerances from the model's scales (as the planar model's): force
  // mu L^2, length L = diagonal of the bounding box.
  Eigen::Vector3d lo = mesh.nodes_m.front(), hi = lo;
  for (const auto& x : mesh.nodes_m) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double L = (hi - lo).norm();
  if (problem_.newton.absolute_tolerance <= 0.0)
    problem_.newton.absolute_tolerance = 1e-10 * problem_.material.ShearModulus_Pa() * L * L;
  if (problem_.newton.increment_tolerance <= 0.0) problem_.newton.increment_tolerance = 1e-11 * L;
  if (!problem_.head) return;
  const auto& head = *problem_.head;
  if (!(std::abs(head.rotation_rad) < 0.5 * M_PI) ||
      (head.rotation_rad != 0.0 && head.head.shape == RigidHead::Shape::kCapsule && head.head.length_m > 0.0 &&
       (head.head.axis - Eigen::Vector3d::UnitZ()).norm() > 1e-12))
    throw InputError("rubber segment model: the head's rotation about its pivot: got " +
                     std::to_string(head.rotation_rad) +
                     " rad, expected below 90 deg either way, and a turning capsule along Z (the axis of the turn)");
  std::vector<std::array<int, 8>> faces;
  for (int i : head.contact_faces) {
    if (mesh.faces.at(i).node_count != 8) throw InputError("rubber segment model: a contact face is not a quad face");
    faces.push_back(mesh.faces[i].nodes);
  }
  contact_points_ = MakeSurfacePoints(faces, mesh.nodes_m, head.start_centre_m);
  for (const SegmentObstacle& ob : head.obstacles) obstacle_points_.push_back(MakeSurfacePoints(faces, mesh.nodes_m, ob.centre_m));
  for (size_t k = 0; k < mesh.nodes_m.size(); ++k) {
    Eigen::Vector3d n;
    const double g = head.head.SignedDistance<double>(mesh.nodes_m[k], head.start_centre_m, &n);
    if (g < -1e-9 * head.head.radius_m) {
      std::ostringstream s;
      s << "the head starts inside the rubber: node " << k << " at (" << mesh.nodes_m[k].transpose() << ") m is " << -g
        << " m inside it (expected a start clear of the rubber surface)";
      throw InputError(s.str());
    }
  }
}

void ApplySegmentFaceKinds(SegmentRubberProblem* p, SegmentHeadLoading* head, EndFaceSupport end_face) {
  if (end_face == EndFaceSupport::kSymmetry && p->mesh.radius_m != 0.0)
    throw InputError("rubber segment model: a symmetric end face needs a straight segment (radius 0)");
  auto fix = [&](const SegmentFace& f, int component) {
    for (int k = 0; k < f.node_count; ++k) p->prescribed.emplace_back(3 * f.nodes[k] + component, 0.0);
  };
  for (size_t i = 0; i < p->mesh.faces.size(); ++i) {
    const SegmentFace& f = p->mesh.faces[i];
    switch (f.kind) {
      case SegmentFaceKind::kFree:
        if (head) head->contact_faces.push_back(static_cast<int>(i));
        break;
      case SegmentFaceKind::kBonded:
        for (int c = 0; c < 3; ++c) fix(f, c);
        break;
      case SegmentFaceKind::kSectionSymmetry:
        fix(f, 0);
        break;
      case SegmentFaceKind::kSegmentSymmetry:
        fix(f, 2);
        break;
      case SegmentFaceKind::kEndFace:
        if (end_face == EndFaceSupport::kSymmetry) fix(f, 2);
        break;
    }
  }
  std::sort(p->prescribed.begin(), p->prescribed.end());
  p->prescribed.erase(std::unique(p->prescribed.begin(), p->prescribed.end(),
                                  [](const auto& a, const auto& b) { return a.first == b.first; }),
                      p->prescribed.end());
}

HeadPose SegmentRubberContactModel::PoseAt(double s) const {
  if (!problem_.head) return {};
  const SegmentHeadLoading& h = *problem_.head;
  if (h.rotation_rad == 0.0) return {h.start_centre_m + s * (h.end_centre_m - h.start_centre_m), 0.0};
  const double angle = std::asin(s * std::sin(h.rotation_rad));   // advance along the start's tangent: s x L sin(theta)
  return {h.pivot_m + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * (h.start_centre_m - h.pivot_m), angle};
}

bool SegmentRubberContactModel::EvaluateFull(const Eigen::VectorXd& u, double s, Eigen::VectorXd* residual,
                                             Eigen::SparseMatrix<double>* tangent) const {
  return Assemble({problem_, elements_, contact_points_, obstacle_points_}, PoseAt(s), u, {}, {residual, tangent});
}

Eigen::VectorXd SegmentRubberContactModel::TangentPredictor(double s) const {
  // fe/increment_control.h LinearisedOnFreeDofs: K_ff dx = -(R_f(u_n; s) + K_fD du_D).
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(free_dofs_.size());
  if (!EvaluateFull(u_, s, &r, &K)) return x;
  Eigen::VectorXd du_D = Eigen::VectorXd::Zero(u_.size());
  for (const auto& [dof, value] : problem_.prescribed) du_D(dof) = s * value - u_(dof);
  const FreeDofLinearisation l = LinearisedOnFreeDofs(K, r, du_D, free_dofs_, global_to_free_);
  SparseDirectSolver solver;
  solver.set_solid_mesh(true);
  const bool symmetric = !problem_.head || problem_.head->contact.friction == 0.0;
  if (!solver.Solve(l.K_ff, symmetric, l.rhs, &x)) x.setZero();
  return x;
}

Eigen::VectorXd SegmentRubberContactModel::Predict(IncrementSystem& system, double s) const {
  Eigen::VectorXd x = system.State();
  const Eigen::Index n_free = static_cast<Eigen::Index>(free_dofs_.size());
  if (has_previous_ && load_factor_ > previous_load_factor_) {
    // Secant predictor: the displacement field of an indentation grows nearly
    // in proportion to the load factor, so extrapolating the last increment
    // starts Newton close to the solution (also for the contact zone, which
    // the tangent at u_n does not see growing). The pressures likewise.
    const double ratio = (s - load_factor_) / (load_factor_ - previous_load_factor_);
    for (Eigen::Index i = 0; i < n_free; ++i) x(i) += ratio * (u_(free_dofs_[i]) - previous_u_(free_dofs_[i]));
    x.tail(pressures_Pa_.size()) +=
          (ratio / problem_.material.ShearModulus_Pa()) * (pressures_Pa_ - previous_pressures_Pa_);
  } else {
    x.head(n_free) += TangentPredictor(s);
  }
  // Keep the predictor only if it gives an admissible state; else halve it.
  return HalvedUntilAdmissible(system, system.State(), x);
}

double SegmentRubberContactModel::MaxPenetration_m(const Eigen::VectorXd& u, const HeadPose& pose) const {
  double max_penetration = 0.0;
  ForEachHeadState(problem_, contact_points_, u, pose,
                      [&](const SurfacePoint&, const Eigen::Vector3d&, const SurfacePointState& st) {
                        if (st.pressure_Pa > 0.0) max_penetration = std::max(max_penetration, -st.gap_m);
                      });
  ForEachObstacleState(problem_, obstacle_points_, u, [&](const SurfacePoint&, const SurfacePointState& st) {
    if (st.pressure_Pa > 0.0) max_penetration = std::max(max_penetration, -st.gap_m);
  });
  return max_penetration;
}

bool SegmentRubberContactModel::SolveAugmented(IncrementSystem& system, double s, Eigen::VectorXd* x,
                                        IncrementReport* report, const Log& log) {
  const int max_aug = problem_.head ? problem_.head->max_augmentations : 0;
  for (int aug = 0; aug <= max_aug; ++aug) {
    const NewtonReport nr = SolveNewton(system, x, problem_.newton, log, &linear_solver_);
    report->newton_iterations += nr.iterations;
    report->chord_steps += nr.chord_steps;
    report->last_residual_norms = nr.residual_norms;
    if (!nr.converged) {
      // Also when an augmentation fails: a state with the rubber pressed into
      // the steel by more than the tolerance is not a result (the step is cut
      // back instead).
      if (problem_.newton.verbose)
        log.Verbose("    increment to s = " + std::to_string(s) + (aug ? " (augmentation " + std::to_string(aug) + ")" : "") +
                    " failed: " + nr.failure);
      return false;
    }
    report->augmentations = aug;
    if (!problem_.head) return true;
    // Augmented Lagrangian (Uzawa) update: lambda <- p; stop once the
    // penetration of every active point is below the tolerance.
    const HeadPose c = PoseAt(s);
    Eigen::VectorXd u_full = system.full();
    for (size_t i = 0; i < free_dofs_.size(); ++i) u_full(free_dofs_[i]) = (*x)(i);
    if (MaxPenetration_m(u_full, c) <= problem_.head->penetration_tolerance_m || aug == max_aug) return true;
    auto update = [](SurfacePoint& cp, const SurfacePointState& st) { cp.multiplier_Pa = st.pressure_Pa; };
    ForEachHeadState(problem_, contact_points_, u_full, c,
                        [&](SurfacePoint& cp, const Eigen::Vector3d&, const SurfacePointState& st) { update(cp, st); });
    ForEachObstacleState(problem_, obstacle_points_, u_full, update);
  }
  return true;
}

void SegmentRubberContactModel::Commit(double s, const Eigen::VectorXd& x) {
  previous_u_ = u_;
  previous_pressures_Pa_ = pressures_Pa_;
  previous_load_factor_ = load_factor_;
  has_previous_ = true;
  for (size_t i = 0; i < free_dofs_.size(); ++i) u_(free_dofs_[i]) = x(i);
  pressures_Pa_ = problem_.material.ShearModulus_Pa() * x.tail(pressures_Pa_.size());
  for (const auto& [dof, value] : problem_.prescribed) u_(dof) = s * value;
  if (problem_.head) {
    const HeadPose c = PoseAt(s);
    ForEachHeadState(problem_, contact_points_, u_, c,
                        [&](SurfacePoint& cp, const Eigen::Vector3d& xp, const SurfacePointState& st) {
                          cp.tangential_traction_Pa = st.tangential_traction_Pa;
                          cp.slipping = st.slipping;
                          cp.position_m = xp;
                          cp.head_centre_m = c.centre_m;
                          cp.head_angle_rad = c.angle_rad;
                        });
  }
  load_factor_ = s;
}

bool SegmentRubberContactModel::SolveAt(double s, IncrementReport* report, const Log& log) {
  IncrementSystem system(*this, s);
  Eigen::VectorXd x = Predict(system, s);
  const std::vector<SurfacePoint> saved = contact_points_;
  const std::vector<std::vector<SurfacePoint>> saved_obstacles = obstacle_points_;
  if (!SolveAugmented(system, s, &x, report, log)) {
    contact_points_ = saved;
    obstacle_points_ = saved_obstacles;
    return false;
  }
  // Displacement and the contact history of the converged state.
  Commit(s, x);
  return true;
}

bool SegmentRubberContactModel::TryAdvanceTo(double target, IncrementReport* report, const Log& log) {
  if (SolveAt(target, report, log)) return true;
  ++report->cutbacks;
  return false;
}

IncrementReport SegmentRubberContactModel::AdvanceTo(double target, const Log& log) {
  return AdvanceWithCutbacks(target, problem_.min_step, problem_.newton.verbose, log, [this] { return load_factor_; },
                             [&](double s, IncrementReport* report) { return SolveAt(s, report, log); });
}

}  // namespace simchair
