#include "fe/planar_rubber_contact_model.h"
#include "fe/increment_control.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "fe/rubber_contact_assembly.h"
#include "fe/sparse_solvers.h"

namespace simchair {

using rubber_contact::Assemble;
using rubber_contact::ElementCoordinates;
using rubber_contact::ForEachContactState;
using rubber_contact::ForEachObstacleState;

// The equilibrium of one load factor: x = [free displacements; q_e = p_e / mu]
// for the two-field elements, or the free displacements alone.
class PlanarRubberContactModel::IncrementSystem : public NonlinearSystem {
 public:
  IncrementSystem(const PlanarRubberContactModel& m, double s)
      : m_(m), s_(s), u_(m.u_), pressures_Pa_(m.pressures_Pa_), n_free_(static_cast<Eigen::Index>(m.free_dofs_.size())) {
    for (const auto& [dof, value] : m.problem_.prescribed) u_(dof) = s * value;
  }
  Eigen::Index size() const { return n_free_ + (m_.mixed_ ? pressures_Pa_.size() : 0); }
  bool Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* r, Eigen::SparseMatrix<double>* K) override {
    for (Eigen::Index i = 0; i < n_free_; ++i) u_(m_.free_dofs_[i]) = x(i);
    if (m_.mixed_) pressures_Pa_ = m_.problem_.material.ShearModulus_Pa() * x.tail(pressures_Pa_.size());
    return Assemble({m_.problem_, m_.elements_, m_.contact_points_, m_.obstacle_points_}, m_.PoseAt(s_), u_, s_,
                    {&m_.global_to_free_, n_free_, m_.mixed_ ? &pressures_Pa_ : nullptr},
                    {r, K, &g_, &m_.tangent_pattern_});
  }
  bool JacobianIsSymmetric() const override {
    return !m_.problem_.indenter || m_.problem_.indenter->contact.friction == 0.0;
  }
  // Static condensation of the element pressures (see Assemble): from the
  // pressure rows mu g^T du - (mu^2 V / K) dq = -r_q,
  //   dq = K / (mu^2 V) (r_q + mu g^T du),
  // and the displacement rows become (K_uu + K/V g g^T) du = -(r_u + K / (mu V) g r_q).
  Eigen::VectorXd ReducedResidual(const Eigen::VectorXd& r) const override {
    if (!m_.mixed_) return r;
    Eigen::VectorXd reduced = r.head(n_free_);
    const double mu = m_.problem_.material.ShearModulus_Pa(), K = m_.problem_.material.bulk_modulus_Pa;
    for (size_t e = 0; e < g_.size(); ++e) {
      const double c = K / (mu * m_.elements_[e].volume) * r(n_free_ + static_cast<Eigen::Index>(e));
      const auto& t = m_.problem_.mesh.triangles[e];
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 2; ++i) {
          const int row = m_.global_to_free_[2 * t[a] + i];
          if (row >= 0) reduced(row) += c * g_[e](2 * a + i);
        }
    }
    return reduced;
  }
  Eigen::VectorXd RecoverStep(const Eigen::VectorXd& r, const Eigen::VectorXd& du) const override {
    if (!m_.mixed_) return du;
    Eigen::VectorXd dx(size());
    dx.head(n_free_) = du;
    const double mu = m_.problem_.material.ShearModulus_Pa(), K = m_.problem_.material.bulk_modulus_Pa;
    for (size_t e = 0; e < g_.size(); ++e) {
      const auto& t = m_.problem_.mesh.triangles[e];
      double g_du = 0.0;
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 2; ++i) {
          const int row = m_.global_to_free_[2 * t[a] + i];
          if (row >= 0) g_du += g_[e](2 * a + i) * du(row);
        }
      const Eigen::Index q = n_free_ + static_cast<Eigen::Index>(e);
      dx(q) = K / (mu * mu * m_.elements_[e].volume) * (r(q) + mu * g_du);
    }
    return dx;
  }
  Eigen::VectorXd State() const {
    Eigen::VectorXd x(size());
    for (Eigen::Index i = 0; i < n_free_; ++i) x(i) = u_(m_.free_dofs_[i]);
    if (m_.mixed_) x.tail(pressures_Pa_.size()) = pressures_Pa_ / m_.problem_.material.ShearModulus_Pa();
    return x;
  }
  const Eigen::VectorXd& full() const { return u_; }
  const Eigen::VectorXd& pressures_Pa() const { return pressures_Pa_; }

 private:
  const PlanarRubberContactModel& m_;
  double s_;
  Eigen::VectorXd u_;
  Eigen::VectorXd pressures_Pa_;
  Eigen::Index n_free_;
  std::vector<T6Vector> g_;   // dv_e/du of the last tangent evaluation (mixed_)
};

PlanarRubberContactModel::PlanarRubberContactModel(RubberContactProblem problem) : problem_(std::move(problem)) {
  const auto& mesh = problem_.mesh;
  const int n_dofs = 2 * static_cast<int>(mesh.nodes_m.size());
  elements_.resize(mesh.triangles.size());
  for (size_t e = 0; e < mesh.triangles.size(); ++e) {
    if (!MakeT6ReferenceData(ElementCoordinates(mesh, mesh.triangles[e]), problem_.kinematics, &elements_[e])) {
      std::ostringstream s;
      s << "rubber mesh: element " << e << " is inverted or degenerate"
        << (problem_.kinematics == PlanarKinematics::kAxisymmetric ? " (or reaches r <= 0 in an axisymmetric model)"
                                                                    : "");
      throw InputError(s.str());
    }
  }
  global_to_free_.assign(n_dofs, 0);
  for (const auto& [dof, value] : problem_.prescribed) {
    if (dof < 0 || dof >= n_dofs) throw InputError("rubber model: prescribed DOF out of range");
    global_to_free_[dof] = -1;
  }
  for (int g = 0; g < n_dofs; ++g) {
    if (global_to_free_[g] < 0) continue;
    global_to_free_[g] = static_cast<int>(free_dofs_.size());
    free_dofs_.push_back(g);
  }
  u_ = Eigen::VectorXd::Zero(n_dofs);
  mixed_ = problem_.mixed_pressure &&
           std::all_of(elements_.begin(), elements_.end(), [](const T6ReferenceData& d) { return d.mean_dilatation; });
  pressures_Pa_ = Eigen::VectorXd::Zero(mixed_ ? static_cast<Eigen::Index>(elements_.size()) : 0);
  previous_pressures_Pa_ = pressures_Pa_;
  // Default tolerances from the model's scales: force mu L (times 2 pi r for
  // an axisymmetric model), length L = diagonal of the bounding box.
  Eigen::Vector2d lo = mesh.nodes_m.front(), hi = lo;
  for (const auto& x : mesh.nodes_m) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double L = (hi - lo).norm();
  double force_scale = problem_.material.ShearModulus_Pa() * L;
  if (problem_.kinematics == PlanarKinematics::kAxisymmetric) force_scale *= 2.0 * M_PI * hi.x();
  if (problem_.newton.absolute_tolerance <= 0.0) problem_.newton.absolute_tolerance = 1e-10 * force_scale;
  if (problem_.newton.increment_tolerance <= 0.0) problem_.newton.increment_tolerance = 1e-11 * L;
  if (problem_.indenter) {
    auto& ind = *problem_.indenter;
    if (!(std::abs(ind.rotation_rad) < 0.5 * M_PI) ||
        (ind.rotation_rad != 0.0 && ind.indenter.shape != RigidIndenter::Shape::kCircle))
      throw InputError("the indenter's rotation about its pivot: got " + std::to_string(ind.rotation_rad) +
                       " rad, expected below 90 deg either way, and a turning indenter a circle (a turned flat or "
                       "punch would change its shape)");
    std::vector<std::array<int, 3>> edges;
    for (int i : ind.contact_edges) edges.push_back(mesh.boundary.at(i).nodes);
    contact_points_ = MakeContactPoints(edges, mesh.nodes_m, problem_.kinematics, ind.start_centre_m);
    for (const RigidObstacle& ob : ind.obstacles)
      obstacle_points_.push_back(MakeContactPoints(edges, mesh.nodes_m, problem_.kinematics, ob.centre_m));
    // The indenter must start outside the rubber: no node inside the steel.
    for (size_t k = 0; k < mesh.nodes_m.size(); ++k) {
      Eigen::Vector2d n;
      const double g = ind.indenter.SignedDistance<double>(mesh.nodes_m[k], ind.start_centre_m, &n);
      if (g < -1e-9 * std::max(ind.indenter.radius_m, ind.indenter.half_width_m)) {
        std::ostringstream s;
        s << "the indenter starts inside the rubber: node " << k << " at (" << mesh.nodes_m[k].x() << ", "
          << mesh.nodes_m[k].y() << ") m is " << -g << " m inside it (expected a start clear of the rubber surface)";
        throw InputError(s.str());
      }
    }
  }
}

void ApplyProfileEdgeKinds(RubberContactProblem* p, IndenterLoading* ind) {
  for (size_t i = 0; i < p->mesh.boundary.size(); ++i) {
    const auto& e = p->mesh.boundary[i];
    switch (e.kind) {
      case ProfileEdgeKind::kFree:
        ind->contact_edges.push_back(static_cast<int>(i));
        break;
      case ProfileEdgeKind::kBonded:
        for (int n : e.nodes) {
          p->prescribed.emplace_back(2 * n, 0.0);
          p->prescribed.emplace_back(2 * n + 1, 0.0);
        }
        break;
      case ProfileEdgeKind::kSymmetry:
        for (int n : e.nodes) p->prescribed.emplace_back(2 * n, 0.0);
        break;
    }
  }
  // A node on two supports is prescribed twice (same value 0): keep one.
  std::sort(p->prescribed.begin(), p->prescribed.end());
  p->prescribed.erase(std::unique(p->prescribed.begin(), p->prescribed.end(),
                                  [](const auto& a, const auto& b) { return a.first == b.first; }),
                      p->prescribed.end());
}

IndenterPose PlanarRubberContactModel::PoseAt(double s) const {
  if (!problem_.indenter) return {};
  const IndenterLoading& ind = *problem_.indenter;
  if (ind.rotation_rad == 0.0) return {ind.start_centre_m + s * (ind.end_centre_m - ind.start_centre_m), 0.0};
  const double angle = std::asin(s * std::sin(ind.rotation_rad));   // advance along the start's tangent: s x L sin(theta)
  return {ind.pivot_m + Eigen::Rotation2Dd(angle) * (ind.start_centre_m - ind.pivot_m), angle};
}

Eigen::Vector2d PlanarRubberContactModel::IndenterCentre() const { return PoseAt(load_factor_).centre_m; }

bool PlanarRubberContactModel::EvaluateFull(const Eigen::VectorXd& u, double s, Eigen::VectorXd* residual,
                                      Eigen::SparseMatrix<double>* tangent) const {
  return Assemble({problem_, elements_, contact_points_, obstacle_points_}, PoseAt(s), u, s, {}, {residual, tangent});
}

Eigen::VectorXd PlanarRubberContactModel::TangentPredictor(double s) const {
  // fe/increment_control.h LinearisedOnFreeDofs: K_ff dx = -(R_f(u_n; s) + K_fD du_D).
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(free_dofs_.size());
  if (!EvaluateFull(u_, s, &r, &K)) return x;
  Eigen::VectorXd du_D = Eigen::VectorXd::Zero(u_.size());
  for (const auto& [dof, value] : problem_.prescribed) du_D(dof) = s * value - u_(dof);
  const FreeDofLinearisation l = LinearisedOnFreeDofs(K, r, du_D, free_dofs_, global_to_free_);
  SparseDirectSolver solver;
  const bool symmetric = !problem_.indenter || problem_.indenter->contact.friction == 0.0;
  if (!solver.Solve(l.K_ff, symmetric, l.rhs, &x)) x.setZero();
  return x;
}

Eigen::VectorXd PlanarRubberContactModel::Predict(IncrementSystem& system, double s) const {
  Eigen::VectorXd x = system.State();
  const Eigen::Index n_free = static_cast<Eigen::Index>(free_dofs_.size());
  if (has_previous_ && load_factor_ > previous_load_factor_) {
    // Secant predictor: the displacement field of an indentation grows nearly
    // in proportion to the load factor, so extrapolating the last increment
    // starts Newton close to the solution (also for the contact zone, which
    // the tangent at u_n does not see growing). The pressures likewise.
    const double ratio = (s - load_factor_) / (load_factor_ - previous_load_factor_);
    for (Eigen::Index i = 0; i < n_free; ++i) x(i) += ratio * (u_(free_dofs_[i]) - previous_u_(free_dofs_[i]));
    if (mixed_)
      x.tail(pressures_Pa_.size()) +=
          (ratio / problem_.material.ShearModulus_Pa()) * (pressures_Pa_ - previous_pressures_Pa_);
  } else {
    x.head(n_free) += TangentPredictor(s);
  }
  // Keep the predictor only if it gives an admissible state; else halve it.
  return HalvedUntilAdmissible(system, system.State(), x);
}

double PlanarRubberContactModel::MaxPenetration_m(const Eigen::VectorXd& u, const IndenterPose& pose) const {
  double max_penetration = 0.0;
  ForEachContactState(problem_, contact_points_, u, pose,
                      [&](const ContactPoint&, const Eigen::Vector2d&, const ContactPointState& st) {
                        if (st.pressure_Pa > 0.0) max_penetration = std::max(max_penetration, -st.gap_m);
                      });
  ForEachObstacleState(problem_, obstacle_points_, u, [&](const ContactPoint&, const ContactPointState& st) {
    if (st.pressure_Pa > 0.0) max_penetration = std::max(max_penetration, -st.gap_m);
  });
  return max_penetration;
}

bool PlanarRubberContactModel::SolveAugmented(IncrementSystem& system, double s, Eigen::VectorXd* x,
                                        IncrementReport* report, const Log& log) {
  const int max_aug = problem_.indenter ? problem_.indenter->max_augmentations : 0;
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
    if (!problem_.indenter) return true;
    // Augmented Lagrangian (Uzawa) update: lambda <- p; stop once the
    // penetration of every active point is below the tolerance.
    const IndenterPose c = PoseAt(s);
    Eigen::VectorXd u_full = system.full();
    for (size_t i = 0; i < free_dofs_.size(); ++i) u_full(free_dofs_[i]) = (*x)(i);
    if (MaxPenetration_m(u_full, c) <= problem_.indenter->penetration_tolerance_m || aug == max_aug) return true;
    auto update = [](ContactPoint& cp, const ContactPointState& st) { cp.multiplier_Pa = st.pressure_Pa; };
    ForEachContactState(problem_, contact_points_, u_full, c,
                        [&](ContactPoint& cp, const Eigen::Vector2d&, const ContactPointState& st) { update(cp, st); });
    ForEachObstacleState(problem_, obstacle_points_, u_full, update);
  }
  return true;
}

void PlanarRubberContactModel::Commit(double s, const Eigen::VectorXd& x) {
  previous_u_ = u_;
  previous_pressures_Pa_ = pressures_Pa_;
  previous_load_factor_ = load_factor_;
  has_previous_ = true;
  for (size_t i = 0; i < free_dofs_.size(); ++i) u_(free_dofs_[i]) = x(i);
  if (mixed_) pressures_Pa_ = problem_.material.ShearModulus_Pa() * x.tail(pressures_Pa_.size());
  for (const auto& [dof, value] : problem_.prescribed) u_(dof) = s * value;
  if (problem_.indenter) {
    const IndenterPose c = PoseAt(s);
    ForEachContactState(problem_, contact_points_, u_, c,
                        [&](ContactPoint& cp, const Eigen::Vector2d& xp, const ContactPointState& st) {
                          cp.tangential_traction_Pa = st.tangential_traction_Pa;
                          cp.slipping = st.slipping;
                          cp.position_m = xp;
                          cp.indenter_centre_m = c.centre_m;
                          cp.indenter_angle_rad = c.angle_rad;
                        });
  }
  load_factor_ = s;
}

bool PlanarRubberContactModel::SolveAt(double s, IncrementReport* report, const Log& log) {
  IncrementSystem system(*this, s);
  Eigen::VectorXd x = Predict(system, s);
  const std::vector<ContactPoint> saved = contact_points_;
  const rubber_contact::ObstaclePoints saved_obstacles = obstacle_points_;
  if (!SolveAugmented(system, s, &x, report, log)) {
    contact_points_ = saved;
    obstacle_points_ = saved_obstacles;
    return false;
  }
  // Displacement and the contact history of the converged state.
  Commit(s, x);
  return true;
}

bool PlanarRubberContactModel::TryAdvanceTo(double target, IncrementReport* report, const Log& log) {
  if (SolveAt(target, report, log)) return true;
  ++report->cutbacks;
  return false;
}

IncrementReport PlanarRubberContactModel::AdvanceTo(double target, const Log& log) {
  return AdvanceWithCutbacks(target, problem_.min_step, problem_.newton.verbose, log, [this] { return load_factor_; },
                             [&](double s, IncrementReport* report) { return SolveAt(s, report, log); });
}

}  // namespace simchair
