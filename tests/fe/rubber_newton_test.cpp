// Newton-Raphson of the rubber models (fe/nonlinear_solver.h,
// fe/planar_rubber_contact_model.h): quadratic convergence near the solution on one
// increment (e_{k+1} <= C e_k^2 on the residual norms), and a clear
// SolverError (state unchanged) when an increment cannot converge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "fe/planar_rubber_contact_model.h"

namespace simchair::rubber_newton_test {
namespace {

RubberContactProblem ShearedBlock(double shear) {
  RubberProfile p;
  const double size = 0.01;
  p.vertices_m = {{0.0, 0.0}, {size, 0.0}, {size, size}, {0.0, size}};
  p.edge_kinds.assign(4, ProfileEdgeKind::kFree);
  MeshSizing s;
  s.element_size_m = size / 4.0;
  s.contact_element_size_m = size / 4.0;
  RubberContactProblem prob;
  prob.mesh = MeshRubberSection(p, s);
  prob.material = HyperelasticMaterial{0.55e6, 0.14e6, 1.0e9};
  // Bottom bonded, top moved sideways and down: inhomogeneous large strain.
  for (size_t k = 0; k < prob.mesh.nodes_m.size(); ++k) {
    const Eigen::Vector2d X = prob.mesh.nodes_m[k];
    if (X.y() < 1e-12) prob.prescribed.emplace_back(2 * k, 0.0), prob.prescribed.emplace_back(2 * k + 1, 0.0);
    if (X.y() > size - 1e-12)
      prob.prescribed.emplace_back(2 * k, shear * size), prob.prescribed.emplace_back(2 * k + 1, -0.1 * size);
  }
  return prob;
}

TEST(RubberNewton, ConvergesQuadratically) {
  RubberContactProblem prob = ShearedBlock(0.3);
  prob.newton.relative_tolerance = 1e-13;  // run down to the round-off floor
  prob.newton.chord_below = 0.0;           // Newton's own rate: the tangent is exact (no chord steps)
  PlanarRubberContactModel model(prob);
  model.AdvanceTo(0.5, Log(Log::Level::kQuiet));
  const IncrementReport r = model.AdvanceTo(1.0, Log(Log::Level::kQuiet));
  ASSERT_EQ(r.cutbacks, 0);
  const auto& n = r.last_residual_norms;
  ASSERT_GE(n.size(), 4u);
  // Last iterations above the round-off floor: log(r_{k+1}) / log(r_k) with
  // norms scaled by the first one, expected 2 for Newton.
  const double floor = 1e-9 * n.front();
  int checked = 0;
  double best = 0.0;
  for (size_t k = 1; k + 1 < n.size(); ++k) {
    if (n[k + 1] <= floor || n[k] >= 1e-2 * n.front()) continue;
    const double rate = std::log(n[k + 1] / n.front()) / std::log(n[k] / n.front());
    std::printf("    |R_%zu| / |R_0| = %.3e -> %.3e: rate %.2f\n", k, n[k] / n.front(), n[k + 1] / n.front(), rate);
    best = std::max(best, rate);
    // Quadratic: e_{k+1} <= C e_k^2 with a modest C (linear convergence
    // would give e_{k+1} ~ c e_k, far above C e_k^2 for e_k ~ 1e-3).
    EXPECT_LT(n[k + 1] / n.front(), 100.0 * std::pow(n[k] / n.front(), 2)) << "iteration " << k;
    ++checked;
  }
  EXPECT_GE(checked, 1);
  EXPECT_GT(best, 1.5);
}

// Chord steps in Newton's quadratic phase (NewtonOptions::chord_below, the
// default) reach the state of plain Newton to its tolerance, with fewer
// factorisations: each chord step is one a Newton step would have made.
TEST(RubberNewton, ChordStepsReachTheNewtonStateWithFewerFactorisations) {
  RubberContactProblem prob = ShearedBlock(0.3);
  RubberContactProblem newton_only = prob;
  newton_only.newton.chord_below = 0.0;
  PlanarRubberContactModel chord(prob), plain(newton_only);
  const Log quiet(Log::Level::kQuiet);
  int chord_factorisations = 0, plain_factorisations = 0, chord_steps = 0;
  for (double s : {0.25, 0.5, 0.75, 1.0}) {
    const IncrementReport c = chord.AdvanceTo(s, quiet), p = plain.AdvanceTo(s, quiet);
    ASSERT_EQ(c.cutbacks + p.cutbacks, 0);
    EXPECT_EQ(p.chord_steps, 0);
    chord_steps += c.chord_steps;
    chord_factorisations += c.newton_iterations - c.chord_steps;
    plain_factorisations += p.newton_iterations;
  }
  std::printf("    factorisations: with chord steps %d (%d chord steps), Newton only %d\n", chord_factorisations,
              chord_steps, plain_factorisations);
  EXPECT_GT(chord_steps, 0);
  EXPECT_LT(chord_factorisations, plain_factorisations);
  const double scale = plain.displacement().lpNorm<Eigen::Infinity>();
  EXPECT_LT((chord.displacement() - plain.displacement()).lpNorm<Eigen::Infinity>(), 1e-8 * scale);
}

// Newton on the two-field elements (the default) and on the condensed
// displacement form solve the same discrete equations: the same state to the
// Newton tolerance, and the two-field iteration needs no more iterations
// (nearly incompressible: K / mu = 725 here).
TEST(RubberNewton, TwoFieldAndDisplacementFormsReachTheSameState) {
  RubberContactProblem prob = ShearedBlock(0.3);
  prob.newton.relative_tolerance = 1e-12;
  RubberContactProblem displacement_form = prob;
  displacement_form.mixed_pressure = false;
  PlanarRubberContactModel mixed(prob), plain(displacement_form);
  const Log quiet(Log::Level::kQuiet);
  int mixed_iterations = 0, plain_iterations = 0;
  for (double s : {0.25, 0.5, 0.75, 1.0}) {
    mixed_iterations += mixed.AdvanceTo(s, quiet).newton_iterations;
    plain_iterations += plain.AdvanceTo(s, quiet).newton_iterations;
  }
  std::printf("    Newton iterations: two-field %d, displacement form %d\n", mixed_iterations, plain_iterations);
  const double scale = plain.displacement().lpNorm<Eigen::Infinity>();
  EXPECT_LT((mixed.displacement() - plain.displacement()).lpNorm<Eigen::Infinity>(), 1e-8 * scale);
  EXPECT_LE(mixed_iterations, plain_iterations);
  // The two-field state is in equilibrium in the displacement form too.
  const Eigen::VectorXd r = mixed.ReactionForces();
  const Eigen::VectorXd r_plain = plain.ReactionForces();
  EXPECT_LT((r - r_plain).norm(), 1e-6 * r_plain.norm());
}

TEST(RubberNewton, FailureIsASolverErrorAndKeepsTheState) {
  RubberContactProblem prob = ShearedBlock(0.5);
  prob.newton.max_iterations = 1;  // cannot converge in one iteration
  prob.min_step = 0.2;
  PlanarRubberContactModel model(prob);
  EXPECT_THROW(model.AdvanceTo(1.0, Log(Log::Level::kQuiet)), SolverError);
  EXPECT_EQ(model.load_factor(), 0.0);
  EXPECT_EQ(model.displacement().norm(), 0.0);
}

TEST(RubberNewton, IndenterStartingInsideIsAnInputError) {
  RubberContactProblem prob = ShearedBlock(0.0);
  prob.prescribed.clear();
  IndenterLoading ind;
  ind.indenter.radius_m = 0.02;
  ind.start_centre_m = Eigen::Vector2d(0.005, 0.01 + 0.02 - 0.001);  // 1 mm inside
  ind.end_centre_m = ind.start_centre_m;
  prob.indenter = ind;
  try {
    PlanarRubberContactModel model(prob);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("starts inside the rubber"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simchair::rubber_newton_test
