#include "fe/rubber_contact_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "fe/sparse_solvers.h"

namespace simchair {
namespace {

T6Coordinates ElementCoordinates(const TriangleMesh6& mesh, const std::array<int, 6>& t) {
  T6Coordinates X;
  for (int a = 0; a < 6; ++a) X.row(a) = mesh.nodes_m[t[a]].transpose();
  return X;
}

T6Vector ElementDisplacement(const Eigen::VectorXd& u, const std::array<int, 6>& t) {
  T6Vector ue;
  for (int a = 0; a < 6; ++a) ue.segment<2>(2 * a) = u.segment<2>(2 * t[a]);
  return ue;
}

// Assembles R(u, s) and (optionally) K over all DOFs; `map` sends a global DOF
// to its row/column or -1 (dropped). Contact history is read from `points`.
// With `pressures_Pa` (one per element) the elements are two-field (u, p)
// (T6MixedInternalForce): the residual gets elements.size() more rows after
// the n_rows displacement rows, mu r_p,e (in force units, so that the merit
// function of the line search weighs them like forces), and K is the tangent
// with the pressures condensed out element by element,
//   K_uu + (K / V_e) g_e g_e^T,
// whose g_e = dv_e/du are returned in *g for the step recovery
// (IncrementSystem::ReducedResidual, RecoverStep).
bool Assemble(const RubberContactProblem& p, const std::vector<T6ReferenceData>& elements,
              const std::vector<ContactPoint>& points, const Eigen::Vector2d& centre, const Eigen::VectorXd& u,
              double s, const std::vector<int>* map, Eigen::Index n_rows, const Eigen::VectorXd* pressures_Pa,
              Eigen::VectorXd* r, Eigen::SparseMatrix<double>* K, std::vector<T6Vector>* g = nullptr) {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(u.size());
  std::vector<Eigen::Triplet<double>> triplets;
  if (K) triplets.reserve(elements.size() * (pressures_Pa ? 169 : 144) + points.size() * 36);
  auto index = [&](int global) { return map ? (*map)[global] : global; };
  const Eigen::Index n_elements = static_cast<Eigen::Index>(elements.size());
  Eigen::VectorXd pressure_rows(pressures_Pa ? n_elements : 0);
  if (K && g) g->resize(elements.size());
  const double mu = p.material.ShearModulus_Pa();
  T6Vector fe;
  T6Matrix Ke;
  T6MixedTangent mixed;
  for (size_t e = 0; e < elements.size(); ++e) {
    const auto& t = p.mesh.triangles[e];
    const T6Vector ue = ElementDisplacement(u, t);
    if (pressures_Pa) {
      const double p_e = (*pressures_Pa)(static_cast<Eigen::Index>(e));
      const double V = elements[e].volume;
      if (K) {
        if (!T6MixedForceAndTangent(elements[e], p.material, ue, p_e, &mixed)) return false;
        fe = mixed.f_u;
        Ke = mixed.K_uu + (p.material.bulk_modulus_Pa / V) * mixed.g * mixed.g.transpose();
        if (g) (*g)[e] = mixed.g;
      } else {
        if (!T6MixedInternalForce<double>(elements[e], p.material, ue, p_e, &fe, &mixed.volume)) return false;
      }
      pressure_rows(static_cast<Eigen::Index>(e)) =
          mu * (mixed.volume - V - V * p_e / p.material.bulk_modulus_Pa);
    } else if (K) {
      if (!T6ForceAndTangent(elements[e], p.material, ue, &fe, &Ke)) return false;
    } else {
      if (!T6InternalForce<double>(elements[e], p.material, ue, &fe)) return false;
    }
    for (int a = 0; a < 6; ++a) {
      full.segment<2>(2 * t[a]) += fe.segment<2>(2 * a);
      if (!K) continue;
      for (int i = 0; i < 2; ++i) {
        const int row = index(2 * t[a] + i);
        if (row < 0) continue;
        for (int b = 0; b < 6; ++b)
          for (int j = 0; j < 2; ++j) {
            const int col = index(2 * t[b] + j);
            if (col >= 0) triplets.emplace_back(row, col, Ke(2 * a + i, 2 * b + j));
          }
      }
    }
  }
  if (p.indenter) {
    Eigen::Matrix<double, 6, 1> rc;
    Eigen::Matrix<double, 6, 6> Kc;
    for (const auto& cp : points) {
      Eigen::Matrix<double, 3, 2> x_edge;
      for (int i = 0; i < 3; ++i)
        x_edge.row(i) = (p.mesh.nodes_m[cp.nodes[i]] + u.segment<2>(2 * cp.nodes[i])).transpose();
      ContactPointResidualAndTangent(cp, p.indenter->indenter, centre, p.indenter->contact, x_edge, &rc,
                                     K ? &Kc : nullptr, nullptr);
      for (int i = 0; i < 3; ++i) {
        full.segment<2>(2 * cp.nodes[i]) += rc.segment<2>(2 * i);
        if (!K) continue;
        for (int a = 0; a < 2; ++a) {
          const int row = index(2 * cp.nodes[i] + a);
          if (row < 0) continue;
          for (int j = 0; j < 3; ++j)
            for (int b = 0; b < 2; ++b) {
              const int col = index(2 * cp.nodes[j] + b);
              if (col >= 0) triplets.emplace_back(row, col, Kc(2 * i + a, 2 * j + b));
            }
        }
      }
    }
  }
  if (p.external_force.size() == full.size()) full -= s * p.external_force;
  r->resize(n_rows + pressure_rows.size());
  if (map) {
    for (Eigen::Index k = 0; k < full.size(); ++k)
      if ((*map)[k] >= 0) (*r)((*map)[k]) = full(k);
  } else {
    r->head(full.size()) = full;
  }
  r->tail(pressure_rows.size()) = pressure_rows;
  if (K) {
    K->resize(n_rows, n_rows);
    K->setFromTriplets(triplets.begin(), triplets.end());
  }
  return true;
}

}  // namespace

// The equilibrium of one load factor: x = [free displacements; q_e = p_e / mu]
// for the two-field elements, or the free displacements alone.
class RubberContactModel::IncrementSystem : public NonlinearSystem {
 public:
  IncrementSystem(const RubberContactModel& m, double s)
      : m_(m), s_(s), u_(m.u_), pressures_Pa_(m.pressures_Pa_), n_free_(static_cast<Eigen::Index>(m.free_dofs_.size())) {
    for (const auto& [dof, value] : m.problem_.prescribed) u_(dof) = s * value;
  }
  Eigen::Index size() const { return n_free_ + (m_.mixed_ ? pressures_Pa_.size() : 0); }
  bool Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* r, Eigen::SparseMatrix<double>* K) override {
    for (Eigen::Index i = 0; i < n_free_; ++i) u_(m_.free_dofs_[i]) = x(i);
    if (m_.mixed_) pressures_Pa_ = m_.problem_.material.ShearModulus_Pa() * x.tail(pressures_Pa_.size());
    return Assemble(m_.problem_, m_.elements_, m_.contact_points_, m_.CentreAt(s_), u_, s_, &m_.global_to_free_,
                    n_free_, m_.mixed_ ? &pressures_Pa_ : nullptr, r, K, &g_);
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
  const RubberContactModel& m_;
  double s_;
  Eigen::VectorXd u_;
  Eigen::VectorXd pressures_Pa_;
  Eigen::Index n_free_;
  std::vector<T6Vector> g_;   // dv_e/du of the last tangent evaluation (mixed_)
};

RubberContactModel::RubberContactModel(RubberContactProblem problem) : problem_(std::move(problem)) {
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
    std::vector<std::array<int, 3>> edges;
    for (int i : ind.contact_edges) edges.push_back(mesh.boundary.at(i).nodes);
    contact_points_ = MakeContactPoints(edges, mesh.nodes_m, problem_.kinematics, ind.start_centre_m);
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

Eigen::Vector2d RubberContactModel::CentreAt(double s) const {
  if (!problem_.indenter) return Eigen::Vector2d::Zero();
  return problem_.indenter->start_centre_m + s * (problem_.indenter->end_centre_m - problem_.indenter->start_centre_m);
}

Eigen::Vector2d RubberContactModel::IndenterCentre() const { return CentreAt(load_factor_); }

bool RubberContactModel::EvaluateFull(const Eigen::VectorXd& u, double s, Eigen::VectorXd* residual,
                                      Eigen::SparseMatrix<double>* tangent) const {
  return Assemble(problem_, elements_, contact_points_, CentreAt(s), u, s, nullptr, u.size(), nullptr, residual,
                  tangent);
}

Eigen::VectorXd RubberContactModel::TangentPredictor(double s) const {
  // Linearisation about the converged state u_n (prescribed DOFs at their old
  // values) with the new loads: K_ff dx = -(R_f(u_n; s) + K_fd du_D). Without
  // it the first iterate moves only the boundary nodes and distorts (even
  // inverts) the elements next to them.
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(free_dofs_.size());
  if (!EvaluateFull(u_, s, &r, &K)) return x;
  Eigen::VectorXd du_D = Eigen::VectorXd::Zero(u_.size());
  for (const auto& [dof, value] : problem_.prescribed) du_D(dof) = s * value - u_(dof);
  Eigen::VectorXd rhs(free_dofs_.size());
  for (size_t i = 0; i < free_dofs_.size(); ++i) rhs(i) = -r(free_dofs_[i]);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(K.nonZeros());
  for (int col = 0; col < K.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int fr = global_to_free_[it.row()];
      if (fr < 0) continue;
      const int fc = global_to_free_[col];
      if (fc >= 0) t.emplace_back(fr, fc, it.value());
      else rhs(fr) -= it.value() * du_D(col);
    }
  }
  Eigen::SparseMatrix<double> Kff(free_dofs_.size(), free_dofs_.size());
  Kff.setFromTriplets(t.begin(), t.end());
  SparseDirectSolver solver;
  const bool symmetric = !problem_.indenter || problem_.indenter->contact.friction == 0.0;
  if (!solver.Solve(Kff, symmetric, rhs, &x)) x.setZero();
  return x;
}

bool RubberContactModel::SolveAt(double s, IncrementReport* report, const Log& log) {
  IncrementSystem system(*this, s);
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
  {
    // Keep the predictor only if it gives an admissible state; else halve it.
    Eigen::VectorXd r;
    Eigen::VectorXd x0 = system.State();
    Eigen::VectorXd dx = x - x0;
    for (int k = 0; k < 8 && !system.Evaluate(x, &r, nullptr); ++k) {
      dx *= 0.5;
      x = x0 + dx;
    }
  }
  const std::vector<ContactPoint> saved = contact_points_;
  const int max_aug = problem_.indenter ? problem_.indenter->max_augmentations : 0;
  Eigen::VectorXd x_converged;
  std::vector<ContactPoint> points_converged;
  for (int aug = 0; aug <= max_aug; ++aug) {
    const NewtonReport nr = SolveNewton(system, &x, problem_.newton, log);
    report->newton_iterations += nr.iterations;
    if (!nr.converged && aug > 0) {
      // An augmentation is a refinement of an already converged penalty
      // solution: if it fails, keep the last converged one.
      if (problem_.newton.verbose) log.Verbose("    augmentation " + std::to_string(aug) + " failed; keeping the last");
      x = x_converged;
      contact_points_ = points_converged;
      break;
    }
    report->last_residual_norms = nr.residual_norms;
    if (!nr.converged) {
      if (problem_.newton.verbose) log.Verbose("    increment to s = " + std::to_string(s) + " failed: " + nr.failure);
      contact_points_ = saved;
      return false;
    }
    report->augmentations = aug;
    if (!problem_.indenter) break;
    x_converged = x;
    points_converged = contact_points_;
    // Augmented Lagrangian (Uzawa) update: lambda <- p; stop once the
    // penetration of every active point is below the tolerance.
    double max_penetration = 0.0;
    const Eigen::Vector2d c = CentreAt(s);
    Eigen::VectorXd u_full = system.full();
    for (size_t i = 0; i < free_dofs_.size(); ++i) u_full(free_dofs_[i]) = x(i);
    for (auto& cp : contact_points_) {
      Eigen::Vector2d xp = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) xp += cp.N[i] * (problem_.mesh.nodes_m[cp.nodes[i]] + u_full.segment<2>(2 * cp.nodes[i]));
      ContactPointState st;
      ContactTraction<double>(cp, problem_.indenter->indenter, c, problem_.indenter->contact, xp, &st);
      if (st.pressure_Pa > 0.0) max_penetration = std::max(max_penetration, -st.gap_m);
    }
    if (max_penetration <= problem_.indenter->penetration_tolerance_m || aug == max_aug) break;
    for (auto& cp : contact_points_) {
      Eigen::Vector2d xp = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) xp += cp.N[i] * (problem_.mesh.nodes_m[cp.nodes[i]] + u_full.segment<2>(2 * cp.nodes[i]));
      ContactPointState st;
      ContactTraction<double>(cp, problem_.indenter->indenter, c, problem_.indenter->contact, xp, &st);
      cp.multiplier_Pa = st.pressure_Pa;
    }
  }
  // Commit: displacement and the contact history of the converged state.
  previous_u_ = u_;
  previous_pressures_Pa_ = pressures_Pa_;
  previous_load_factor_ = load_factor_;
  has_previous_ = true;
  for (size_t i = 0; i < free_dofs_.size(); ++i) u_(free_dofs_[i]) = x(i);
  if (mixed_) pressures_Pa_ = problem_.material.ShearModulus_Pa() * x.tail(pressures_Pa_.size());
  for (const auto& [dof, value] : problem_.prescribed) u_(dof) = s * value;
  if (problem_.indenter) {
    const Eigen::Vector2d c = CentreAt(s);
    for (auto& cp : contact_points_) {
      Eigen::Vector2d xp = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) xp += cp.N[i] * (problem_.mesh.nodes_m[cp.nodes[i]] + u_.segment<2>(2 * cp.nodes[i]));
      ContactPointState st;
      ContactTraction<double>(cp, problem_.indenter->indenter, c, problem_.indenter->contact, xp, &st);
      cp.tangential_traction_Pa = st.tangential_traction_Pa;
      cp.slipping = st.slipping;
      cp.position_m = xp;
      cp.indenter_centre_m = c;
    }
  }
  load_factor_ = s;
  return true;
}

IncrementReport RubberContactModel::AdvanceTo(double target, const Log& log) {
  IncrementReport report;
  double step = target - load_factor_;
  while (load_factor_ < target - 1e-14) {
    step = std::min(step, target - load_factor_);
    const double s = load_factor_ + step;
    if (SolveAt(s, &report, log)) {
      step *= 1.5;  // let the step grow back after a cutback
      continue;
    }
    ++report.cutbacks;
    step *= 0.5;
    if (step < problem_.min_step) {
      std::ostringstream m;
      m << "rubber contact: Newton-Raphson did not converge from load factor " << load_factor_ << " towards "
        << target << " even with the step cut back " << report.cutbacks << " times to " << step;
      throw SolverError(m.str());
    }
    if (problem_.newton.verbose) log.Verbose("    cutback: step " + std::to_string(step));
  }
  report.load_factor = load_factor_;
  return report;
}

Eigen::Vector2d RubberContactModel::IndenterForce_N() const {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  const auto states = ContactStates();
  for (size_t i = 0; i < states.size(); ++i) f -= contact_points_[i].weight * states[i].traction_Pa;
  return f;
}

std::vector<ContactPointState> RubberContactModel::ContactStates() const {
  std::vector<ContactPointState> states(contact_points_.size());
  if (!problem_.indenter) return states;
  const Eigen::Vector2d c = IndenterCentre();
  for (size_t k = 0; k < contact_points_.size(); ++k) {
    const auto& cp = contact_points_[k];
    Eigen::Vector2d xp = Eigen::Vector2d::Zero();
    for (int i = 0; i < 3; ++i) xp += cp.N[i] * (problem_.mesh.nodes_m[cp.nodes[i]] + u_.segment<2>(2 * cp.nodes[i]));
    // The committed history equals this state, so evaluate with the state
    // before the commit: the traction follows from multiplier and gap; the
    // tangential part was committed as tau_n.
    ContactPoint frozen = cp;
    ContactTraction<double>(frozen, problem_.indenter->indenter, c, problem_.indenter->contact, xp, &states[k]);
    states[k].slipping = cp.slipping;  // from the increment that produced this state
  }
  return states;
}

Eigen::VectorXd RubberContactModel::ReactionForces() const {
  Eigen::VectorXd r;
  EvaluateFull(u_, load_factor_, &r, nullptr);
  return r;
}

double RubberContactModel::ReferenceVolume() const {
  double v = 0.0;
  for (const auto& e : elements_) v += e.volume;
  return v;
}

double RubberContactModel::Volume() const {
  double v = 0.0;
  for (size_t e = 0; e < elements_.size(); ++e) v += elements_[e].volume * T6Stresses(elements_[e], problem_.material, ElementDisplacement(u_, problem_.mesh.triangles[e])).dilatation;
  return v;
}

VtkUnstructuredGrid RubberContactModel::DeformedGrid() const {
  const auto& mesh = problem_.mesh;
  VtkUnstructuredGrid g;
  const Eigen::Index n = static_cast<Eigen::Index>(mesh.nodes_m.size());
  g.points.resize(n, 3);
  VtkField disp{"displacement_m", Eigen::MatrixXd::Zero(n, 3)};
  for (Eigen::Index k = 0; k < n; ++k) {
    g.points.row(k) << mesh.nodes_m[k].x() + u_(2 * k), mesh.nodes_m[k].y() + u_(2 * k + 1), 0.0;
    disp.values.row(k) << u_(2 * k), u_(2 * k + 1), 0.0;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(mesh.triangles.size());
  VtkField vm{"von_Mises_Pa", Eigen::MatrixXd::Zero(m, 1)}, pr{"pressure_Pa", Eigen::MatrixXd::Zero(m, 1)};
  for (Eigen::Index e = 0; e < m; ++e) {
    const auto& t = mesh.triangles[e];
    g.cells.emplace_back(t.begin(), t.end());
    g.cell_types.push_back(VtkCellType::kQuadraticTriangle);
    const T6StressResult sr = T6Stresses(elements_[e], problem_.material, ElementDisplacement(u_, t));
    vm.values(e, 0) = sr.von_mises_Pa;
    pr.values(e, 0) = sr.pressure_Pa;
  }
  // The deformed points stay Float64; the fields are for colouring and
  // warping a picture (the curves' numbers are in the CSV tables), so single
  // precision: a full reference run stays under 30 MB (issue 15).
  for (VtkField* f : {&disp, &vm, &pr}) f->precision = VtkPrecision::kFloat32;
  g.point_data.push_back(std::move(disp));
  g.cell_data.push_back(std::move(vm));
  g.cell_data.push_back(std::move(pr));
  return g;
}

}  // namespace simchair
