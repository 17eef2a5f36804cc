#include "fe/indentation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "meshes/whole_section_mesh.h"

namespace simchair {
namespace {

// Before each increment: the caller's request to stop (IndentationStepping::cancel).
void StopIfCancelled(const IndentationSetup& setup) {
  if (setup.stepping.cancel != nullptr && setup.stepping.cancel->load(std::memory_order_relaxed))
    throw Cancelled(setup.name + ": interrupted");
}

std::string Format(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

RubberContactProblem PlanarProblem(const IndentationSetup& setup, const Log& log) {
  RubberContactProblem problem = setup.problem;
  if (log.level() == Log::Level::kVerbose) problem.newton.verbose = true;
  return problem;
}

}  // namespace

std::unique_ptr<IndentationModel> MakeIndentationModel(const IndentationSetup& setup, int dimension,
                                                       const Log& log) {
  if (dimension == kPlanarIndentationDimension)
    return std::make_unique<PlanarRubberContactModel>(PlanarProblem(setup, log));
  if (dimension == kSolidIndentationDimension)
    return std::make_unique<SegmentRubberContactModel>(
        SegmentProblemFromSection(PlanarProblem(setup, log), setup.segment));
  throw InputError(setup.name + ": model dimension " + std::to_string(dimension) +
                   ": expected 2 (the planar section model) or 3 (the 3-D segment)");
}

PlanarRubberContactModel PlanarIndentationModel(const IndentationSetup& setup, const Log& log) {
  return PlanarRubberContactModel(PlanarProblem(setup, log));
}

namespace {

// Appends the model's converged state to the curve as row i.
class CurveRecorder {
 public:
  CurveRecorder(const IndentationSetup& setup, const IndentationModel& model, const IndentationObserver& observer,
                IndentationCurve* curve)
      : setup_(setup), model_(model), observer_(observer), curve_(curve) {}
  void operator()(int i) const {
    curve_->depth_m.push_back(model_.load_factor() * setup_.max_depth_m);
    // A solid: mirrored about the segment's symmetry plane (z cancels).
    const double length = model_.dimension() == kSolidIndentationDimension ? 2.0 : setup_.effective_length_m;
    Eigen::Vector3d f = model_.IndenterForce_N() * length * (setup_.half_model ? 2.0 : 1.0);
    if (setup_.half_model) f.x() = 0.0;  // the halves' x forces cancel
    if (model_.dimension() == kSolidIndentationDimension) f.z() = 0.0;
    f.head<2>() = (setup_.R_section_model * f.head<2>()).eval();
    curve_->force_N.push_back(f);
    const Eigen::Vector3d approach(setup_.approach.x(), setup_.approach.y(), 0.0);
    curve_->contact_width_m.push_back(model_.ContactWidth_m(approach, setup_.half_model));
    if (observer_) observer_(i, curve_->depth_m.back(), model_);
  }

 private:
  const IndentationSetup& setup_;
  const IndentationModel& model_;
  const IndentationObserver& observer_;
  IndentationCurve* curve_;
};

void LogIncrement(const IndentationSetup& setup, const std::string& which, double depth_m, const IncrementReport& r,
                  const Log& log) {
  std::ostringstream msg;
  msg << "increment " << which << ", depth " << Format(depth_m * 1e3) << " of " << Format(setup.max_depth_m * 1e3)
      << " mm, " << r.newton_iterations
      << " Newton iterations, " << r.augmentations << " augmentations"
      << (r.cutbacks ? ", " + std::to_string(r.cutbacks) + " cutbacks" : "");
  log.Progress(setup.name, msg.str());
  log.Verbose(setup.name + ": " + msg.str());
}

// Rows at exactly i/n of the depth, each increment cut back internally.
IndentationCurve SolveFixedIncrements(const IndentationSetup& setup, IndentationModel& model, int increments,
                                      const Log& log, const IndentationObserver& observer) {
  IndentationCurve curve;
  curve.elements = model.elements();
  const CurveRecorder record(setup, model, observer, &curve);
  record(0);
  for (int i = 1; i <= increments; ++i) {
    StopIfCancelled(setup);
    IncrementReport r;
    try {
      r = model.AdvanceTo(static_cast<double>(i) / increments, log);
    } catch (const SolverError& e) {
      std::ostringstream m;
      m << setup.name << ", increment " << i << "/" << increments << " (depth "
        << Format(model.load_factor() * setup.max_depth_m * 1e3) << " mm converged of "
        << Format(setup.max_depth_m * 1e3) << " mm): " << e.what();
      throw SolverError(m.str());
    }
    curve.newton_iterations += r.newton_iterations;
    curve.cutbacks += r.cutbacks;
    record(i);
    LogIncrement(setup, std::to_string(i) + "/" + std::to_string(increments), curve.depth_m.back(), r, log);
  }
  return curve;
}

// The longest next depth step (m) for which linear interpolation between the
// last row and the next stays within the tolerance: the error of the chord
// over a step h is h^2 |F''| / 8, F'' from the divided differences of the
// last three rows (it lags by a row, so the tolerance is kept below the 1 %
// the tables promise), and at most max_growth x the depth reached.
double TableStepLimit_m(const IndentationStepping& st, const IndentationCurve& c) {
  const size_t n = c.depth_m.size();
  const double d = c.depth_m.back();
  double h = st.max_growth * d;
  if (n < 3 || d <= 0.0) return h;
  const double d0 = c.depth_m[n - 3], d1 = c.depth_m[n - 2], d2 = c.depth_m[n - 1];
  const Eigen::Vector3d s1 = (c.force_N[n - 2] - c.force_N[n - 3]) / (d1 - d0);
  const Eigen::Vector3d s2 = (c.force_N[n - 1] - c.force_N[n - 2]) / (d2 - d1);
  const double second = (2.0 * (s2 - s1) / (d2 - d0)).norm();
  const double f = c.force_N.back().norm();
  if (second > 0.0 && f > 0.0) h = std::min(h, std::sqrt(8.0 * st.interpolation_tolerance * f / second));
  return h;
}

// Where the rubber cannot go on: the depth reached, the most distorted
// element and what to change.
[[noreturn]] void ThrowCannotGoOn(const IndentationSetup& setup, const IndentationModel& model, double step,
                                  const IncrementReport& last) {
  const double d = model.load_factor() * setup.max_depth_m;
  const ElementDistortion w = model.MostDistortedElement();
  std::ostringstream m;
  m << setup.name << ": the rubber cannot be pressed deeper than " << Format(d * 1e3) << " mm of the "
    << Format(setup.max_depth_m * 1e3) << " mm asked for";
  if (setup.rubber_thickness_m > 0.0) m << " (" << Format(100.0 * d / setup.rubber_thickness_m) << " % of its thickness)";
  m << ": Newton-Raphson did not converge even with the depth step cut back to " << Format(step * setup.max_depth_m * 1e3)
    << " mm (" << last.newton_iterations << " iterations in the last attempts). The most distorted element, " << w.element
    << " at (" << Format(w.position_m.x() * 1e3) << ", " << Format(w.position_m.y() * 1e3)
    << ") mm in the model's section, is stretched " << Format(w.stretch_ratio) << ":1 (smallest det F "
    << Format(w.min_jacobian) << "; 9:1 is 200 % strain in plane strain, about where rubbers tear), where the rubber "
    << "is squeezed out, folds or locks. To change: ask for less depth "
    << "(model.max_depth_fraction below " << Format(setup.rubber_thickness_m > 0.0 ? d / setup.rubber_thickness_m : 0.0)
    << "), refine the mesh there (model.contact_element_size), or take a thicker or harder rubber.";
  throw SolverError(m.str());
}

// Automatic load stepping (IndentationStepping); every converged state a row.
IndentationCurve SolveAdaptive(const IndentationSetup& setup, IndentationModel& model, int increments,
                               const Log& log, const IndentationObserver& observer) {
  const IndentationStepping& st = setup.stepping;
  IndentationCurve curve;
  curve.elements = model.elements();
  const CurveRecorder record(setup, model, observer, &curve);
  record(0);
  const double longest = 1.0 / increments;
  const double first_row = st.first_row_depth_m / setup.max_depth_m;   // in s
  double step = longest;
  int row = 0;
  IncrementReport attempts;   // since the last row
  while (model.load_factor() < 1.0 - 1e-12) {
    StopIfCancelled(setup);
    const double s = model.load_factor();
    double limit = std::min(longest, 1.0 - s);
    if (s > 0.0) limit = std::min(limit, TableStepLimit_m(st, curve) / setup.max_depth_m);
    if (first_row > s + 1e-12 && first_row < 1.0) limit = std::min(limit, first_row - s);
    step = std::min(step, limit);
    IncrementReport r;
    const bool ok = model.TryAdvanceTo(1.0 - s - step < 1e-9 ? 1.0 : s + step, &r, log);
    attempts.newton_iterations += r.newton_iterations;
    attempts.cutbacks += r.cutbacks;
    attempts.augmentations = r.augmentations;
    curve.newton_iterations += r.newton_iterations;
    if (!ok) {
      ++curve.cutbacks;
      step *= 0.5;
      if (step < st.min_step) ThrowCannotGoOn(setup, model, step, attempts);
      continue;
    }
    record(++row);
    LogIncrement(setup, std::to_string(row), curve.depth_m.back(), attempts, log);
    if (attempts.cutbacks == 0 && r.newton_iterations <= st.easy_iterations) step *= 1.5;
    else if (r.newton_iterations > st.hard_iterations) step *= 0.7;
    attempts = IncrementReport();
  }
  return curve;
}

}  // namespace

IndentationCurve SolveIndentation(const IndentationSetup& setup, IndentationModel& model, int increments,
                                  const Log& log, const IndentationObserver& observer) {
  if (setup.stepping.adaptive) return SolveAdaptive(setup, model, increments, log, observer);
  return SolveFixedIncrements(setup, model, increments, log, observer);
}

IndentationCurve RunIndentation(const IndentationSetup& setup, int increments, const Log& log,
                                const IndentationObserver& observer) {
  const std::unique_ptr<IndentationModel> model = MakeIndentationModel(setup, kPlanarIndentationDimension, log);
  return SolveIndentation(setup, *model, increments, log, observer);
}

IndentationSetup OnWholeSection(const IndentationSetup& half) {
  if (!half.half_model || !half.problem.indenter)
    throw InputError(half.name + ": the whole section of a setup that is not a symmetric half with an indenter");
  IndentationSetup whole = half;
  whole.name = half.name + "_whole";
  whole.half_model = false;
  RubberContactProblem& p = whole.problem;
  p.mesh = WholeSectionFromHalf(half.problem.mesh);
  p.prescribed.clear();
  p.indenter->contact_edges.clear();
  ApplyProfileEdgeKinds(&p, &*p.indenter);
  return whole;
}

IndentationSetup TurnedAboutPivot(const IndentationSetup& whole, const Eigen::Vector2d& pivot_m) {
  if (whole.half_model || !whole.problem.indenter)
    throw InputError(whole.name + ": an indenter turned about a pivot needs the whole section (OnWholeSection)");
  IndentationSetup turned = whole;
  turned.name = whole.name + "_turned";
  IndenterLoading& ind = *turned.problem.indenter;
  const Eigen::Vector2d arm = ind.start_centre_m - pivot_m;
  const double L = arm.norm();
  if (!(L > 0.0) || std::abs(arm.dot(whole.approach)) > 1e-9 * L || !(whole.max_depth_m < L)) {
    std::ostringstream m;
    m << whole.name << ": the pivot at (" << pivot_m.x() << ", " << pivot_m.y() << ") m, " << L
      << " m from the indenter's start: expected it across the approach from the start and farther than the depth "
      << whole.max_depth_m << " m";
    throw InputError(m.str());
  }
  // A turn theta > 0 (counter-clockwise) moves the centre along z x (c_0 - A).
  const double sense = (Eigen::Vector2d(-arm.y(), arm.x()).dot(whole.approach) > 0.0) ? 1.0 : -1.0;
  ind.pivot_m = pivot_m;
  ind.rotation_rad = sense * std::asin(whole.max_depth_m / L);
  return turned;
}

std::vector<IndentationCurve> OnCommonRows(const std::vector<IndentationCurve>& curves) {
  std::vector<double> depths;
  for (const auto& c : curves) depths.insert(depths.end(), c.depth_m.begin(), c.depth_m.end());
  std::sort(depths.begin(), depths.end());
  const double end = depths.empty() ? 0.0 : depths.back();
  depths.erase(std::unique(depths.begin(), depths.end(),
                           [end](double a, double b) { return std::abs(b - a) <= 1e-9 * end; }),
               depths.end());
  std::vector<IndentationCurve> out;
  for (const auto& c : curves) {
    IndentationCurve r = c;
    r.depth_m.clear(), r.force_N.clear(), r.contact_width_m.clear();
    size_t i = 1;
    for (double d : depths) {
      while (i + 1 < c.depth_m.size() && c.depth_m[i] < d - 1e-9 * end) ++i;
      const double w = std::clamp((d - c.depth_m[i - 1]) / (c.depth_m[i] - c.depth_m[i - 1]), 0.0, 1.0);
      r.depth_m.push_back(d);
      r.force_N.push_back((1.0 - w) * c.force_N[i - 1] + w * c.force_N[i]);
      r.contact_width_m.push_back((1.0 - w) * c.contact_width_m[i - 1] + w * c.contact_width_m[i]);
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace simchair
