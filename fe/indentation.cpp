#include "fe/indentation.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace simchair {
namespace {

std::string Format(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The chord of the contact zone across the approach: the points pressed
// beyond the contact's smoothing (20 x its pressure), mirrored for a half model.
double ContactWidth_m(const IndentationSetup& setup, const RubberContactModel& model) {
  const Eigen::Vector2d across(-setup.approach.y(), setup.approach.x());
  double lo = 1e300, hi = -1e300;
  for (const auto& st : model.ContactStates()) {
    if (st.pressure_Pa <= 20.0 * setup.problem.indenter->contact.smoothing_Pa) continue;  // in contact
    const double c = st.position_m.dot(across);
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  if (setup.half_model) return hi >= lo ? 2.0 * std::max(std::abs(hi), std::abs(lo)) : 0.0;
  return hi >= lo ? hi - lo : 0.0;
}

}  // namespace

RubberContactModel IndentationModel(const IndentationSetup& setup, const Log& log) {
  RubberContactProblem problem = setup.problem;
  if (log.level() == Log::Level::kVerbose) problem.newton.verbose = true;
  return RubberContactModel(std::move(problem));
}

IndentationCurve SolveIndentation(const IndentationSetup& setup, RubberContactModel& model, int increments,
                                  const Log& log, const IndentationObserver& observer) {
  IndentationCurve curve;
  curve.elements = static_cast<int>(setup.problem.mesh.triangles.size());
  const double factor = setup.half_model ? 2.0 : 1.0;
  auto record = [&](int i) {
    curve.depth_m.push_back(model.load_factor() * setup.max_depth_m);
    Eigen::Vector2d f = model.IndenterForce_N() * setup.effective_length_m * factor;
    if (setup.half_model) f.x() = 0.0;  // the halves' x forces cancel
    curve.force_N.push_back(f);
    curve.contact_width_m.push_back(ContactWidth_m(setup, model));
    if (observer) observer(i, curve.depth_m.back(), model);
  };
  record(0);
  for (int i = 1; i <= increments; ++i) {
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
    std::ostringstream msg;
    msg << "increment " << i << "/" << increments << ", depth " << Format(curve.depth_m.back() * 1e3) << " mm, "
        << r.newton_iterations << " Newton iterations, " << r.augmentations << " augmentations"
        << (r.cutbacks ? ", " + std::to_string(r.cutbacks) + " cutbacks" : "");
    log.Progress(setup.name, msg.str());
    log.Verbose(setup.name + ": " + msg.str());
  }
  return curve;
}

IndentationCurve RunIndentation(const IndentationSetup& setup, int increments, const Log& log,
                                const IndentationObserver& observer) {
  RubberContactModel model = IndentationModel(setup, log);
  return SolveIndentation(setup, model, increments, log, observer);
}

}  // namespace simchair
