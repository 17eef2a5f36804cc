#include "pipeline/run_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/spring_table.h"
#include "pipeline/end_to_end_run.h"
#include "stages/all_stages.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open (rerun `simchair run` into its directory)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not valid JSON: " + e.what());
  }
}

// The column's largest value, at least 0 (a depth is negative while the ring is not touched).
double LargestValue(const SpringTable& table, const std::string& column) {
  if (!table.HasColumn(column)) return kNaN;
  return std::max(0.0, table.Column(column).maxCoeff());
}

// |value| of the summary.csv peak `name`.
double PeakMagnitude(const SummaryRow& row, const std::string& name) {
  const auto& names = SummaryPeakNames();
  return std::abs(row.peaks[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())].value);
}

// The ring contacts of summary.json and, from timeseries.csv (its rows hold
// every column's peak sample), the guide ring's depth and the peak von
// Mises stress at A-A. A passage written as csv.gz or mat has neither: NaN.
void ReadPassageDetails(PassageFacts* p) {
  p->hold_down.depth_m = kNaN;  // not a column of the time series
  p->guide_ring.depth_m = kNaN;
  p->stress_AA_MPa = kNaN;
  p->hold_down.peak = PeakMagnitude(p->row, "hold_down_M_Nm");
  p->guide_ring.peak = PeakMagnitude(p->row, "guide_ring_F_N");
  if (!fs::exists(p->dir / "summary.json")) {  // a summary.csv without its passages: its peaks alone
    p->hold_down.time_s = p->guide_ring.time_s = kNaN;
    return;
  }
  const nlohmann::json summary = ReadJson(p->dir / "summary.json");
  try {
    for (const nlohmann::json& c : summary.value("ring_contacts", nlohmann::json::array())) {
      RingContact& ring = c.at("ring").get<std::string>() == "hold_down" ? p->hold_down : p->guide_ring;
      ring.time_s += c.at("t_off_s").get<double>() - c.at("t_on_s").get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError((p->dir / "summary.json").string() + ": ring_contacts: " + e.what());
  }
  const fs::path series = p->dir / "timeseries.csv";
  if (!fs::exists(series)) return;
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 1;
  const SpringTable table = ReadSpringTable(series, options);
  p->guide_ring.depth_m = LargestValue(table, "guide_ring_depth_m");
  p->stress_AA_MPa = LargestValue(table, "vm_AA_max_MPa");
}

// The spectrum entry of fatigue/damage.csv with the largest share of the yearly damage.
std::string FatigueGoverns(const fs::path& damage_csv) {
  if (!fs::exists(damage_csv)) return "";
  const SpringTable t = ReadSpringTable(damage_csv, SpectrumDamageContract().ReadOptions());
  Eigen::Index best = 0;
  t.Column("damage_fraction").maxCoeff(&best);
  SummaryRow row;
  row.load_case_id = static_cast<int>(t.values(best, t.ColumnIndex("load_case_id")));
  row.speed_m_per_s = t.values(best, t.ColumnIndex("speed_m_per_s"));
  char share[64];
  std::snprintf(share, sizeof(share), " (%.0f %% of the damage)", 100.0 * t.values(best, t.ColumnIndex("damage_fraction")));
  return CaseName(row) + share;
}

bool SameCase(const SummaryRow& a, const SummaryRow& b) {
  return a.load_case_id == b.load_case_id && std::abs(a.speed_m_per_s - b.speed_m_per_s) <= 1e-9;
}

std::string CaseList(const std::vector<PassageFacts>& passages, const std::vector<PassageFacts>& other) {
  std::string out;
  for (const PassageFacts& p : passages)
    if (std::none_of(other.begin(), other.end(), [&](const PassageFacts& o) { return SameCase(p.row, o.row); }))
      out += (out.empty() ? "" : ", ") + CaseName(p.row);
  return out;
}

}  // namespace

std::string CaseName(const SummaryRow& row) {
  char text[64];
  std::snprintf(text, sizeof(text), "LC%d %.2f m/s", row.load_case_id, row.speed_m_per_s);
  return text;
}

GoverningInfo Describe(Governing q) {
  switch (q) {
    case Governing::kC: return {"|C|", "kN", 1e-3, "C_abs_N"};
    case Governing::kMC: return {"|M_C|", "N m", 1.0, "MC_abs_Nm"};
    case Governing::kStressAA: return {"von Mises stress at A-A", "MPa", 1.0, "vm_AA_max_MPa"};
  }
  return {"?", "?", 1.0, "?"};
}

double Value(const PassageFacts& p, Governing q) {
  if (q == Governing::kStressAA) return p.stress_AA_MPa;  // MPa, as its column
  return PeakMagnitude(p.row, Describe(q).column);
}

std::string BeyondMark(const RunComparison& c, const CaseChange& change) {
  std::string mark = c.a.passages[change.a].row.WithinCurves() ? "" : "A";
  if (!c.b.passages[change.b].row.WithinCurves()) mark += mark.empty() ? "B" : " B";
  return mark;
}

DesignFacts ReadDesignFacts(const fs::path& run_dir) {
  CheckRunFinished(run_dir);
  DesignFacts d;
  d.dir = run_dir;
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 1;
  const SpringTable summary = ReadSpringTable(run_dir / "summary.csv", options);
  const std::vector<SummaryRow> rows = ReadSummaryTable(run_dir / "summary.csv");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    PassageFacts p;
    p.row = rows[r];
    p.dir = StageFolder(SimulateStage(), run_dir) / SimulateRunName(p.row.load_case_id, p.row.speed_m_per_s);
    p.damage_per_passage = summary.HasColumn("damage_per_passage")
                               ? summary.values(static_cast<Eigen::Index>(r), summary.ColumnIndex("damage_per_passage"))
                               : kNaN;
    ReadPassageDetails(&p);
    d.passages.push_back(std::move(p));
  }
  d.damage_per_year = d.years_to_damage_1 = kNaN;
  const fs::path fatigue = StageFolder(FatigueStage(), run_dir);
  if (fs::exists(fatigue / "fatigue.json")) {
    const nlohmann::json f = ReadJson(fatigue / "fatigue.json");
    d.damage_per_year = f.value("damage_per_year", kNaN);
    const nlohmann::json years = f.value("years_to_damage_1", nlohmann::json());
    d.years_to_damage_1 = years.is_number() ? years.get<double>() : std::numeric_limits<double>::infinity();
  }
  d.fatigue_governs = FatigueGoverns(SpectrumDamageContract().InRun(run_dir));
  d.inputs = ReadRunInputs(run_dir);
  return d;
}

std::size_t RunComparison::Governs(const DesignFacts& d, Governing q) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < d.passages.size(); ++i)
    if (Value(d.passages[i], q) > Value(d.passages[best], q)) best = i;
  return best;
}

RunComparison CompareRunDirectories(const fs::path& run_a, const fs::path& run_b, bool common_only) {
  RunComparison c;
  c.a = ReadDesignFacts(run_a);
  c.b = ReadDesignFacts(run_b);
  c.only_a = CaseList(c.a.passages, c.b.passages);
  c.only_b = CaseList(c.b.passages, c.a.passages);
  if (!common_only && !(c.only_a.empty() && c.only_b.empty()))
    throw InputError("the runs have different load cases or speeds (only in " + run_a.string() + ": " +
                     (c.only_a.empty() ? "none" : c.only_a) + "; only in " + run_b.string() + ": " +
                     (c.only_b.empty() ? "none" : c.only_b) +
                     "); rerun them alike, or give --common-only to compare the cases both have");
  for (std::size_t i = 0; i < c.a.passages.size(); ++i)
    for (std::size_t j = 0; j < c.b.passages.size(); ++j)
      if (SameCase(c.a.passages[i].row, c.b.passages[j].row)) c.cases.push_back({i, j, 0.0});
  if (c.cases.empty())
    throw InputError("no load case and speed appear in both " + (run_a / "summary.csv").string() + " and " +
                     (run_b / "summary.csv").string());
  for (CaseChange& change : c.cases) {
    for (const Governing q : kGoverningQuantities) {
      const double governing = Value(c.a.passages[c.Governs(c.a, q)], q);
      const double delta = std::abs(Value(c.b.passages[change.b], q) - Value(c.a.passages[change.a], q));
      if (std::isfinite(delta) && governing > 0.0) change.weight = std::max(change.weight, delta / governing);
    }
  }
  // Cases whose passage left a table (in A or B) are ranked apart, after
  // those from computed curves only (issue 27): an extension's peak is no
  // result to rank a design by.
  for (CaseChange& change : c.cases)
    change.within_curves = c.a.passages[change.a].row.WithinCurves() && c.b.passages[change.b].row.WithinCurves();
  std::stable_sort(c.cases.begin(), c.cases.end(), [](const CaseChange& x, const CaseChange& y) {
    if (x.within_curves != y.within_curves) return x.within_curves;
    return x.weight > y.weight;
  });
  c.inputs_recorded = c.a.inputs.has_value() && c.b.inputs.has_value();
  if (c.inputs_recorded) c.differences = DifferingInputs(*c.a.inputs, *c.b.inputs);
  return c;
}

}  // namespace simchair
