#include "pipeline/design_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "pipeline/design_sweep.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/paper_statements.h"
#include "pipeline/peak_validity.h"
#include "pipeline/run_comparison.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Text(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

// The file's value of each key of an input: a number, else InputError naming the entry.
std::vector<double> BaseValues(const toml::table& root, const SensitivityInput& input) {
  std::vector<double> values;
  for (const std::string& key : input.keys) {
    const toml::node_view<const toml::node> node = root.at_path(key);
    if (!node)
      throw InputError(input.where + ": " + key + " is not a key of the installation (expected a dotted key the file "
                                                  "sets, e.g. liner.swing_damping)");
    if (const auto i = node.value_exact<int64_t>()) values.push_back(static_cast<double>(*i));
    else if (const auto d = node.value_exact<double>()) values.push_back(*d);
    else throw InputError(input.where + ": " + key + " is not a number in the file; only numbers can be varied");
  }
  return values;
}

SensitivityLevel MakeLevel(const SensitivityPlan& plan, std::size_t i, bool high) {
  const SensitivityInput& input = plan.inputs[i];
  SensitivityLevel level{i, high, {}, {}};
  const double x = high ? input.high : input.low;
  SweepGrid grid;
  for (std::size_t k = 0; k < input.keys.size(); ++k) {
    level.values.push_back(input.factor ? plan.base_values[i][k] * x : x);
    grid.keys.push_back(input.keys[k]);
    grid.values.push_back({level.values.back()});
  }
  const std::string where = input.where + ", " + (high ? "high" : "low") + " level " + Text(x) +
                            (input.factor ? " (factor)" : "");
  try {
    level.installation = SweepPointInstallation(plan.base_file, grid, 0);
    ParseInstallation(level.installation, fs::absolute(plan.base_file).lexically_normal());
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  return level;
}

}  // namespace

std::string SensitivityLevel::Name() const { return std::to_string(input + 1) + (high ? "-high" : "-low"); }

SensitivityInput ParseSensitivityOption(const std::string& text) {
  static const std::regex pattern(R"(([A-Za-z0-9_.]+)=(x?)([-+0-9.eE]+):([-+0-9.eE]+))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw InputError("--vary: got '" + text + "', expected KEY=LOW:HIGH (absolute, the key's unit) or "
                     "KEY=xLOW:HIGH (factors), e.g. liner.swing_damping=500:3000");
  SensitivityInput input;
  input.keys = {m[1]};
  input.name = m[1];
  input.factor = m[2] == "x";
  try {
    input.low = std::stod(m[3]);
    input.high = std::stod(m[4]);
  } catch (const std::exception&) {
    throw InputError("--vary " + text + ": LOW and HIGH must be numbers");
  }
  input.where = "--vary " + text;
  if (!(input.low <= input.high)) throw InputError(input.where + ": low " + Text(input.low) + " > high " +
                                                   Text(input.high) + ", expected low <= high");
  if (input.factor && !(input.low > 0.0)) throw InputError(input.where + ": factors must be positive");
  return input;
}

SensitivityPlan PlanSensitivity(const fs::path& base_file, const std::vector<SensitivityInput>& inputs) {
  if (inputs.empty())
    throw InputError(base_file.string() + ": nothing to vary: expected a [sensitivity] table (inputs = [...]) or "
                                          "--vary KEY=LOW:HIGH");
  SensitivityPlan plan;
  plan.base_file = base_file;
  plan.inputs = inputs;
  toml::table root;
  try {
    root = toml::parse_file(base_file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(base_file.string() + ": TOML syntax error: " + std::string(e.description()));
  }
  for (const SensitivityInput& input : inputs) plan.base_values.push_back(BaseValues(root, input));
  for (std::size_t i = 0; i < inputs.size(); ++i)
    for (const bool high : {false, true}) plan.levels.push_back(MakeLevel(plan, i, high));
  return plan;
}

const std::vector<StudyQuantity>& StudyQuantities() {
  static const std::vector<StudyQuantity> quantities = {
      {"C_abs_N", "peak |C| (N)"},
      {"MC_abs_Nm", "peak |M_C| (N m)"},
      {"MC_y_abs_Nm", "peak |M_Cy| (N m)"},
      {"vm_AA_max_MPa", "peak von Mises stress at A-A (MPa)"},
      {"damage_per_year", "damage per year"},
      {"years_to_damage_1", "years to D = 1"},
  };
  return quantities;
}

std::vector<double> GoverningQuantities(const fs::path& run_dir) {
  const DesignFacts d = ReadDesignFacts(run_dir);
  const auto& names = SummaryPeakNames();
  const std::size_t mcy = static_cast<std::size_t>(std::find(names.begin(), names.end(), "MC_y_Nm") - names.begin());
  std::vector<double> q = {0.0, 0.0, 0.0, 0.0, d.damage_per_year, d.years_to_damage_1};
  for (const PassageFacts& p : d.passages) {
    q[0] = std::max(q[0], Value(p, Governing::kC));
    q[1] = std::max(q[1], Value(p, Governing::kMC));
    q[2] = std::max(q[2], std::abs(p.row.peaks[mcy].value));
    q[3] = std::isnan(p.stress_AA_MPa) ? kNaN : std::max(q[3], p.stress_AA_MPa);
  }
  return q;
}

std::string GoverningPeaksValidity(const fs::path& run_dir) {
  const DesignFacts d = ReadDesignFacts(run_dir);
  const auto& names = SummaryPeakNames();
  std::string out;
  for (const auto& [column, label] : {std::pair<const char*, const char*>{"C_abs_N", "|C|"},
                                      {"MC_abs_Nm", "|M_C|"}, {"MC_y_Nm", "|M_Cy|"}}) {
    const std::size_t peak = static_cast<std::size_t>(std::find(names.begin(), names.end(), column) - names.begin());
    const PassageFacts* governing = nullptr;
    for (const PassageFacts& p : d.passages)
      if (peak < p.row.peaks.size() &&
          (governing == nullptr || std::abs(p.row.peaks[peak].value) > std::abs(governing->row.peaks[peak].value)))
        governing = &p;
    if (governing == nullptr) continue;
    const std::string validity = PeakValidity(governing->row, peak);
    if (validity == "computed curves only") continue;
    char where[64];
    std::snprintf(where, sizeof where, " (LC%d %.2f m/s): ", governing->row.load_case_id,
                  governing->row.speed_m_per_s);
    out += std::string(out.empty() ? "" : "; ") + label + where + validity;
  }
  return out.empty() ? "computed curves only" : out;
}

void WriteSensitivityOutputs(const SensitivityPlan& plan, const SensitivityResult& result, const fs::path& dir,
                             const Log& log);

namespace {

RunOptions StudyRunOptions(const fs::path& out_dir, int jobs) {
  RunOptions options;
  options.jobs = jobs;
  options.write_report = false;
  options.stage_cache_dir = out_dir / "sensitivity" / "cache";
  options.out_dir = out_dir;
  return options;
}

// Level l of the plan into DIR/sensitivity/levels/<name>/run: its governing
// quantities, or NaN and the message where its solver did not converge.
std::vector<double> RunLevel(const SensitivityPlan& plan, std::size_t l, const fs::path& out_dir, int jobs,
                             const Log& log, std::string* failed, std::string* statements, std::string* validity) {
  const SensitivityLevel& level = plan.levels[l];
  log.Progress("sensitivity", "level " + std::to_string(l + 1) + " of " + std::to_string(plan.levels.size()) + ": " +
                                  plan.inputs[level.input].name + (level.high ? " high" : " low"));
  const fs::path dir = out_dir / "sensitivity" / "levels" / level.Name();
  WriteFileAtomically(dir / "installation.toml", level.installation);
  RunOptions options = StudyRunOptions(out_dir, jobs);
  options.out_dir = dir / "run";
  try {
    const Installation installation = LoadInstallation(dir / "installation.toml");
    RunEndToEnd(installation, options, log);
    *statements = PaperStatementsHolding(options.out_dir, installation.rope.speed_m_per_s);
    *validity = GoverningPeaksValidity(options.out_dir);
    return GoverningQuantities(options.out_dir);
  } catch (const SolverError& e) {
    log.Warning("sensitivity: level " + level.Name() + " (" + plan.inputs[level.input].name +
                (level.high ? " high" : " low") + ") not computed: " + e.what());
    *failed = e.what();
    return std::vector<double>(StudyQuantities().size(), kNaN);
  }
}

}  // namespace

void RunSensitivityLevel(const SensitivityPlan& plan, std::size_t k, const fs::path& out_dir, int jobs,
                         const Log& log) {
  if (k > plan.levels.size())
    throw InputError("--level: got " + std::to_string(k) + ", expected 0 (the file as it is) .. " +
                     std::to_string(plan.levels.size()) + " (the levels)");
  if (k == 0) {
    RunEndToEnd(LoadInstallation(plan.base_file), StudyRunOptions(out_dir, jobs), log);
    return;
  }
  std::string failed, statements, validity;
  RunLevel(plan, k - 1, out_dir, jobs, log, &failed, &statements, &validity);
  if (!failed.empty()) throw SolverError("sensitivity level " + plan.levels[k - 1].Name() + ": " + failed);
}

SensitivityResult RunSensitivity(const SensitivityPlan& plan, const fs::path& out_dir, int jobs, const Log& log) {
  const fs::path study = out_dir / "sensitivity";
  SensitivityResult result;
  log.Progress("sensitivity", "the file as it is");
  RunOptions options = StudyRunOptions(out_dir, jobs);
  const Installation base = LoadInstallation(plan.base_file);
  RunEndToEnd(base, options, log);
  result.base = GoverningQuantities(out_dir);
  result.base_statements = PaperStatementsHolding(out_dir, base.rope.speed_m_per_s);
  result.base_validity = GoverningPeaksValidity(out_dir);
  for (std::size_t l = 0; l < plan.levels.size(); ++l) {
    result.failed.emplace_back();
    result.level_statements.emplace_back();
    result.level_validity.emplace_back();
    result.levels.push_back(RunLevel(plan, l, out_dir, jobs, log, &result.failed.back(),
                                     &result.level_statements.back(), &result.level_validity.back()));
  }
  WriteSensitivityOutputs(plan, result, study, log);
  // The base run's report, now with the chart (every stage reused).
  options.write_report = true;
  RunEndToEnd(LoadInstallation(plan.base_file), options, log);
  std::string failed;
  for (std::size_t l = 0; l < plan.levels.size(); ++l)
    if (!result.failed[l].empty())
      failed += std::string(failed.empty() ? "" : "; ") + plan.levels[l].Name() + " (" +
                plan.inputs[plan.levels[l].input].name + ")";
  if (!failed.empty())
    throw SolverError("sensitivity: not computed, the solver did not converge: " + failed + " (" +
                      (study / "levels").string() + "/<level>/run/run-incomplete.txt says why); the other levels are "
                      "in " + (study / "sensitivity.csv").string());
  return result;
}

std::string PaperStatementsHolding(const fs::path& run_dir, double nominal_speed_m_per_s) {
  int applicable = 0, holding = 0;
  std::string failing;
  for (const PaperStatement& s : CheckPaperStatements(ReadDesignFacts(run_dir), nominal_speed_m_per_s)) {
    if (!s.applicable) continue;
    ++applicable;
    if (s.holds) ++holding;
    else failing += std::string(failing.empty() ? "" : " ") + s.text.substr(0, s.text.find(':'));
  }
  return std::to_string(holding) + "/" + std::to_string(applicable) + (failing.empty() ? "" : " (not " + failing + ")");
}

std::vector<std::size_t> RankInputs(const SensitivityPlan& plan, const SensitivityResult& result,
                                    std::size_t quantity) {
  std::vector<double> span(plan.inputs.size(), 0.0);
  for (std::size_t l = 0; l < plan.levels.size(); ++l)
    for (std::size_t q = 0; q < result.base.size(); ++q) {
      if (quantity != kAllQuantities && q != quantity) continue;
      const double b = result.base[q], v = result.levels[l][q];
      if (std::isfinite(b) && std::isfinite(v) && b != 0.0)
        span[plan.levels[l].input] = std::max(span[plan.levels[l].input], std::abs(v - b) / std::abs(b));
    }
  std::vector<std::size_t> order(plan.inputs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return span[x] > span[y]; });
  return order;
}

}  // namespace simchair
