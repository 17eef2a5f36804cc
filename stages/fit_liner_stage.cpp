#include "core/units.h"
#include "stages/fit_liner_stage.h"

#include "core/table_provenance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "characteristics/liner_moment_equation.h"
#include "characteristics/liner_moment_fit.h"
#include "characteristics/pulltest_data.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gnuplot.h"
#include "core/spring_table.h"
#include "stages/passage_table_checks.h"
#include "stages/stage_inputs.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"
#include "simchair/version.h"

namespace simchair {
namespace {

constexpr int kTableRows = 201;

struct TableRange {
  double phi_min = 0.0, phi_max = 0.0;
};

// The measured phi range without the down-weighted points (their phi is the
// suspect reading).
TableRange MeasuredRange(const LinerMomentFit& fit) {
  std::vector<bool> flagged(fit.samples().size(), false);
  for (const DownWeightedPoint& d : fit.down_weighted()) flagged[d.sample] = true;
  TableRange r{1e300, -1e300};
  for (std::size_t i = 0; i < fit.samples().size(); ++i) {
    if (flagged[i]) continue;
    r.phi_min = std::min(r.phi_min, fit.samples()[i].phi_rad);
    r.phi_max = std::max(r.phi_max, fit.samples()[i].phi_rad);
  }
  return r;
}

std::string PlotScript(const LinerMomentFit& fit, const SpringTable& table, double tension_N) {
  std::ostringstream s;
  s.precision(10);
  std::vector<bool> flagged(fit.samples().size(), false);
  for (const DownWeightedPoint& d : fit.down_weighted()) flagged[d.sample] = true;
  std::vector<double> tensions;
  for (const LinerMomentSample& p : fit.samples()) {
    if (std::find(tensions.begin(), tensions.end(), p.rope_tension_N) == tensions.end()) {
      tensions.push_back(p.rope_tension_N);
    }
  }
  for (std::size_t k = 0; k < tensions.size(); ++k) {
    std::vector<std::vector<double>> points, curve;
    for (std::size_t i = 0; i < fit.samples().size(); ++i) {
      const LinerMomentSample& p = fit.samples()[i];
      if (p.rope_tension_N == tensions[k] && !flagged[i]) points.push_back({p.phi_rad / kDegree, p.M_Nm});
    }
    const TableRange r = MeasuredRange(fit);
    for (int i = 0; i <= 100; ++i) {
      const double phi = r.phi_min + (r.phi_max - r.phi_min) * i / 100.0;
      curve.push_back({phi / kDegree, fit.Moment(phi, tensions[k])});
    }
    s << GnuplotDataBlock("points" + std::to_string(k), points, 10)
      << GnuplotDataBlock("curve" + std::to_string(k), curve, 10);
  }
  std::vector<std::vector<double>> down_weighted, band;
  for (const DownWeightedPoint& d : fit.down_weighted()) down_weighted.push_back({d.phi_rad / kDegree, d.M_Nm});
  if (down_weighted.empty()) down_weighted.push_back({std::nan(""), std::nan("")});  // an empty block is an error
  for (Eigen::Index i = 0; i < table.values.rows(); ++i)
    band.push_back({table.values(i, 0) / kDegree, table.values(i, 1), table.values(i, 2), table.values(i, 3)});
  s << GnuplotDataBlock("flagged", down_weighted, 10) << GnuplotDataBlock("table", band, 10)
    << "set title 'Liner righting moment from the pull test (paper Eq. 2, Fig. 6), form: " << fit.chosen().name
    << "'\nset xlabel 'side swing phi [deg]'\nset ylabel 'liner moment about y0, M [N m]'\n"
    << "set grid\nset key top right\nset style fill transparent solid 0.3 noborder\n"
    << "plot $table using 1:3:4 with filledcurves lc rgb '#d08080' title '95 % band at " << tension_N / 1e3
    << " kN (installation)', $table using 1:2 with lines lw 2 lc rgb '#a00000' title 'fit at " << tension_N / 1e3
    << " kN'";
  for (std::size_t k = 0; k < tensions.size(); ++k) {
    s << ", $points" << k << " using 1:2 with points pt 7 ps 0.6 lc " << k + 1 << " title 'measured, "
      << tensions[k] / 1e3 << " kN', $curve" << k << " using 1:2 with lines dt 2 lc " << k + 1
      << " notitle";
  }
  s << ", $flagged using 1:2 with points pt 6 ps 1.6 lw 2 lc rgb 'black' title 'down-weighted (outliers)'\n";
  return s.str();
}

nlohmann::json FitReport(const LinerMomentFit& fit, const FitLinerStageInputs& inputs, const std::string& hash,
                         const PullTest& test) {
  using nlohmann::json;
  json j;
  j["producer"] = "simchair fit-liner";
  j["version"] = kVersion;
  j["input_hash"] = hash;
  j["pulltest"] = test.file_name;
  j["pulltest_geometry"] = inputs.pulltest_geometry.string();
  j["equation"] = "paper Eq. (2); M = righting moment of the liner on the grip about +y0, negative for phi > 0";
  j["points"] = fit.samples().size();
  j["model_form"] = fit.chosen().name;
  j["formula"] = fit.chosen().formula;
  j["tension_reference_N"] = fit.tension_reference_N();
  j["installation_rope_tension_N"] = inputs.rope_tension_N;
  j["measured_tension_range_N"] = {fit.tension_min_N(), fit.tension_max_N()};
  j["measured_phi_range_rad"] = {fit.phi_min_rad(), fit.phi_max_rad()};
  const std::vector<std::string> names = fit.model().parameter_names();
  json parameters = json::object();
  for (std::size_t i = 0; i < names.size(); ++i) parameters[names[i]] = fit.parameters()(static_cast<Eigen::Index>(i));
  for (const auto& [name, value] : fit.model().constants()) parameters[name] = value;
  j["parameters"] = parameters;
  j["parameter_order"] = names;
  json covariance = json::array();
  for (Eigen::Index r = 0; r < fit.covariance().rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < fit.covariance().cols(); ++c) row.push_back(fit.covariance()(r, c));
    covariance.push_back(row);
  }
  j["covariance"] = covariance;
  j["noise_scale_Nm"] = fit.noise_scale_Nm();
  j["residual_rms_Nm"] = fit.residual_rms_Nm();
  j["loss"] = {{"type", "cauchy"},
               {"scale_in_sigma", fit.options().cauchy_scale},
               {"down_weight_threshold", fit.options().down_weight_threshold}};
  j["band"] = {{"probability", fit.options().band_probability},
               {"kind", "confidence band of the fitted curve, +- t quantile x sqrt(g^T C g)"},
               {"t_quantile", fit.band_quantile()}};
  json flagged = json::array();
  for (const DownWeightedPoint& d : fit.down_weighted()) {
    flagged.push_back({{"line", d.line},
                       {"series", d.series},
                       {"rope_tension_N", d.rope_tension_N},
                       {"phi_deg", d.phi_rad / kDegree},
                       {"M_Nm", d.M_Nm},
                       {"residual_Nm", d.residual_Nm},
                       {"weight", d.weight}});
  }
  j["down_weighted_points"] = flagged;
  json candidates = json::array();
  for (const LinerModelCandidate& c : fit.candidates()) {
    json k = {{"form", c.name}, {"converged", c.converged}, {"parameters", c.num_parameters}};
    if (c.converged) {
      k["noise_scale_Nm"] = c.noise_scale_Nm;
      k["residual_rms_Nm"] = c.residual_rms_Nm;
      k["cross_validation_rms_Nm"] = std::isfinite(c.cross_validation_rms_Nm) ? json(c.cross_validation_rms_Nm) : json();
      k["aicc"] = c.aicc;
      k["bic"] = c.bic;
      k["down_weighted"] = c.down_weighted.size();
    }
    if (!c.message.empty()) k["message"] = c.message;
    candidates.push_back(k);
  }
  j["model_choice"] = {{"criterion", std::to_string(fit.options().cross_validation_folds) +
                                         "-fold cross-validation RMS over the points no form down-weighted"},
                       {"chosen", fit.chosen().name},
                       {"candidates", candidates}};
  return j;
}

}  // namespace

const StageDescriptor& FitLinerStage() {
  static const StageDescriptor stage = WithTasks(WithInputs<FitLinerStageInputs>({
      "fit-liner",
      "liner-fit-1",
      {"rope.tension"},
      {{"liner.pulltest", [](const Installation& i) { return i.liner.pulltest; }},
       {"liner.pulltest_geometry", [](const Installation& i) { return i.liner.pulltest_geometry; }}},
      {},
      {&LinerMomentContract()}}), &FitLinerStageTasks);
  return stage;
}

std::string FitLinerStageInputHash(const FitLinerStageInputs& inputs) {
  return InputHashOf(FitLinerStage(), {}, CanonicalText(inputs), {});
}

std::string FitLinerStageInputHash(const Installation& installation) {
  return FitLinerStageInputHash(FitLinerStageInputs::From(installation));
}

void CheckLinerTensionRange(const Installation& installation, bool allow_far_extrapolation) {
  CheckLinerTensionRange(FitLinerStageInputs::From(installation), allow_far_extrapolation);
}

void CheckLinerTensionRange(const FitLinerStageInputs& inputs, bool allow_far_extrapolation) {
  const PullTest test = ReadPullTest(inputs.pulltest, 12);
  double lo = 0.0, hi = 0.0;
  for (const auto& [series, tension_N] : test.Series()) {
    lo = lo == 0.0 ? tension_N : std::min(lo, tension_N);
    hi = std::max(hi, tension_N);
  }
  const double tension = inputs.rope_tension_N;
  if (allow_far_extrapolation || (tension >= lo / kFarTensionExtrapolationFactor &&
                                  tension <= hi * kFarTensionExtrapolationFactor))
    return;
  std::ostringstream message;
  message << inputs.source.string() << ": rope.tension = " << tension << " N lies far outside the tensions of "
          << "the pull test " << test.file_name << " (" << lo << " .. " << hi << " N): its fit would be extrapolated "
          << "to " << tension / (tension > hi ? hi : lo) << " times the nearest measured tension; expected a pull test "
          << "at the installation's tension (within " << lo / kFarTensionExtrapolationFactor << " .. "
          << hi * kFarTensionExtrapolationFactor << " N), or --allow-tension-extrapolation to fit anyway";
  throw InputError(message.str());
}

namespace {

// InputError unless the fitted table is a righting moment: with F_pull's sign
// flipped the fit gave M(5 deg) = +1484 N m, a moment that tips the chair over.
void CheckFitOpposesTheSwing(const SpringTable& table, const LinerMomentFit& fit, double tension,
                             const std::string& pulltest_file) {
  try {
    CheckLinerTable(table, LinerMomentContract().file);
  } catch (const InputError& e) {
    char moment[64];
    std::snprintf(moment, sizeof moment, "%+.4g", fit.Moment(5.0 * kDegree, tension));
    throw InputError(pulltest_file + ": the liner moment fitted to this pull test does not oppose the swing (M(5 deg) "
                     "= " + moment + " N m; expected M < 0 for phi > 0, a righting moment): is the sign of F_pull_N "
                     "flipped? (paper Eq. 2, docs/conventions.md) Nothing written. [" + e.what() + "]");
  }
}

}  // namespace

void RunFitLinerStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log,
                      const FitLinerOptions& options) {
  RunFitLinerStage(FitLinerStageInputs::From(installation), out_dir, log, options);
}

void RunFitLinerStage(const FitLinerStageInputs& inputs, const std::filesystem::path& out_dir, const Log& log,
                      const FitLinerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string hash = FitLinerStageInputHash(inputs);
  const double tension = inputs.rope_tension_N;  // positive: core/parameter_checks.cpp
  CheckLinerTensionRange(inputs, options.allow_far_tension_extrapolation);
  const PullTest test = ReadPullTest(inputs.pulltest, 12);
  for (const std::string& warning : test.warnings) log.Warning("fit-liner: " + warning);
  const PullTestGeometry geometry = ReadPullTestGeometry(inputs.pulltest_geometry);
  std::vector<LinerMomentSample> samples;
  for (const PullTestPoint& p : test.points) {
    samples.push_back({p.phi_rad, p.rope_tension_N, LinerMomentFromPullTest(geometry, p), p.series, p.line});
  }
  const LinerMomentFit fit = LinerMomentFit::Fit(samples, DefaultLinerModels(samples));

  const bool extrapolated = tension < fit.tension_min_N() || tension > fit.tension_max_N();
  if (extrapolated) {
    log.Warning("fit-liner: rope.tension " + std::to_string(tension) + " N lies outside the pull test's tensions [" +
                std::to_string(fit.tension_min_N()) + ", " + std::to_string(fit.tension_max_N()) +
                "] N; the curve is extrapolated in tension (its band says how far to trust it)");
  }
  const TableRange range = MeasuredRange(fit);
  Eigen::VectorXd phi(kTableRows), M(kTableRows), M_lo(kTableRows), M_hi(kTableRows);
  for (int i = 0; i < kTableRows; ++i) {
    phi(i) = range.phi_min + (range.phi_max - range.phi_min) * i / (kTableRows - 1);
    const LinerMomentFit::Value v = fit.MomentWithBand(phi(i), tension);
    M(i) = v.M_Nm, M_lo(i) = v.lo_Nm, M_hi(i) = v.hi_Nm;
  }
  SpringTable table =
      LinerMomentContract().TableOf({{"phi_rad", phi}, {"M_Nm", M}, {"M_lo_Nm", M_lo}, {"M_hi_Nm", M_hi}});
  if (!table.values.allFinite()) throw SolverError("fit-liner: the fitted curve is not finite");
  CheckFitOpposesTheSwing(table, fit, tension, test.file_name);
  table.metadata = NewTableMetadata("simchair fit-liner", hash);
  auto& m = table.metadata.entries;
  m.emplace_back("quantity", "righting moment of the liner on the grip about +y0 (paper Eq. 2, Fig. 6); "
                             "negative for phi > 0");
  m.emplace_back("rope_tension_N", std::to_string(tension));
  m.emplace_back("model_form", fit.chosen().name);
  m.emplace_back("band", "M_lo_Nm, M_hi_Nm: 95 % confidence band of the fitted curve");
  m.emplace_back("out_of_range", "linear_extension");
  m.emplace_back("out_of_range_note", "beyond the measured phi range the curve continues with its end slope "
                                      "(not validated by the pull test)");
  if (extrapolated) m.emplace_back("tension_extrapolated", "yes: rope.tension outside the pull test's tensions");
  AddProvenance(LinerTableProvenance(inputs.rope_tension_N, inputs.pulltest, inputs.pulltest_geometry), &table.metadata);
  const std::string json = FitReport(fit, inputs, hash, test).dump(2) + "\n";
  const std::string script = PlotScript(fit, table, tension);

  LinerMomentContract().CheckWritten(table);
  WriteSpringTable(out_dir / LinerMomentContract().file, table);
  WriteFileAtomically(out_dir / "liner_fit.json", json);
  RenderSvgPlot(out_dir / "liner_fit.svg", script, log);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char line[400];
  std::snprintf(line, sizeof line,
                "fit-liner: %zu points, form '%s' (cross-validation RMS %.3g N m), residual RMS %.3g N m, "
                "%zu point(s) down-weighted; M(5 deg) = %.4g N m at %.4g kN (%.3f s)",
                samples.size(), fit.chosen().name.c_str(), fit.chosen().cross_validation_rms_Nm,
                fit.residual_rms_Nm(), fit.down_weighted().size(), fit.Moment(5.0 * kDegree, tension),
                tension / 1e3, seconds);
  log.Info(line);
  for (const DownWeightedPoint& d : fit.down_weighted()) {
    std::snprintf(line, sizeof line, "fit-liner: down-weighted %s line %d (series %d, phi %.4g deg): residual %.4g N m",
                  test.file_name.c_str(), d.line, d.series, d.phi_rad / kDegree, d.residual_Nm);
    log.Info(line);
  }
}

}  // namespace simchair
