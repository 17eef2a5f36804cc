#include "pipeline/design_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/peak_summary.h"
#include "stages/stage_stamp.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

bool SameRun(const SummaryRow& a, const SummaryRow& b) {
  return a.load_case_id == b.load_case_id && std::abs(a.speed_m_per_s - b.speed_m_per_s) <= 1e-9;
}

// What each stage reads (docs/architecture.md), for "what input changed".
const char* StageInputs(const std::string& stage) {
  if (stage == "ring") return "[guide_ring.steel]";
  if (stage == "rubber") return "[hold_down_ring], [guide_ring], [rubbers.*]";
  if (stage == "fit-liner") return "[liner], rope.tension, the pull-test files";
  if (stage == "combine") return "the ring and rubber tables, guide_ring.position_deg, hold_down_ring.lever";
  return "the carrier, bull wheel, load cases, [simulation] and the tables";
}

// The stages whose input hashes differ between the two run directories.
std::string ChangedInputs(const fs::path& run_a, const fs::path& run_b) {
  std::string out;
  for (const char* stage : {"ring", "rubber", "fit-liner", "combine"}) {
    const auto a = ReadStageStamp(run_a / stage), b = ReadStageStamp(run_b / stage);
    if (!a || !b || a->input_hash != b->input_hash)
      out += std::string("  ") + stage + ": " + StageInputs(stage) + "\n";
  }
  int simulate_changed = 0, simulate_both = 0;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(run_a / "simulate", ec)) {
    const auto a = ReadStageStamp(entry.path());
    const auto b = ReadStageStamp(run_b / "simulate" / entry.path().filename());
    if (!a || !b) continue;
    ++simulate_both;
    if (a->input_hash != b->input_hash) ++simulate_changed;
  }
  if (simulate_changed > 0)
    out += "  simulate: " + std::to_string(simulate_changed) + " of " + std::to_string(simulate_both) +
           " passages (" + StageInputs("simulate") + ")\n";
  return out.empty() ? "  none: every stage read the same inputs\n" : out;
}

struct Change {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  std::size_t peak = 0;
  double a = 0.0, b = 0.0;
  double relative = 0.0;  // |B - A| / |A|; infinity for a peak that appeared or vanished
  bool within_a = true, within_b = true;  // the peak from computed curves only (summary.csv P_within_curves)
  bool Within() const { return within_a && within_b; }
};

// Which run's peak rests on a table's extension: "A", "B", "A B" or "".
std::string BeyondMark(const Change& c) {
  std::string mark = c.within_a ? "" : "A";
  if (!c.within_b) mark += mark.empty() ? "B" : " B";
  return mark;
}

std::string RunList(const std::vector<SummaryRow>& rows) {
  std::string out;
  char item[64];
  for (const SummaryRow& r : rows) {
    std::snprintf(item, sizeof(item), "%sLC%d at %.2f m/s", out.empty() ? "" : ", ", r.load_case_id, r.speed_m_per_s);
    out += item;
  }
  return out;
}

}  // namespace

std::string CompareRuns(const fs::path& run_a, const fs::path& run_b) {
  CheckRunFinished(run_a);
  CheckRunFinished(run_b);
  const std::vector<SummaryRow> a = ReadSummaryTable(run_a / "summary.csv");
  const std::vector<SummaryRow> b = ReadSummaryTable(run_b / "summary.csv");
  const auto& names = SummaryPeakNames();
  std::vector<Change> changes;
  std::vector<SummaryRow> only_a, only_b;
  for (const SummaryRow& ra : a) {
    const auto match = std::find_if(b.begin(), b.end(), [&](const SummaryRow& rb) { return SameRun(ra, rb); });
    if (match == b.end()) {
      only_a.push_back(ra);
      continue;
    }
    for (std::size_t p = 0; p < names.size(); ++p) {
      const double va = ra.peaks[p].value, vb = match->peaks[p].value;
      const double relative = va != 0.0 ? std::abs(vb - va) / std::abs(va)
                              : vb != 0.0 ? std::numeric_limits<double>::infinity()
                                          : 0.0;
      changes.push_back({ra.load_case_id, ra.speed_m_per_s, p, va, vb, relative, ra.peaks[p].within_curves,
                         match->peaks[p].within_curves});
    }
  }
  for (const SummaryRow& rb : b)
    if (std::none_of(a.begin(), a.end(), [&](const SummaryRow& ra) { return SameRun(ra, rb); })) only_b.push_back(rb);
  if (changes.empty())
    throw InputError("no load case and speed appear in both " + (run_a / "summary.csv").string() + " and " +
                     (run_b / "summary.csv").string());

  // Peaks from computed curves only first, those resting on a table's
  // extension (in A or B) ranked apart after them; largest changes first in
  // each; within equal changes, the summary's order.
  std::stable_sort(changes.begin(), changes.end(), [](const Change& x, const Change& y) {
    if (x.Within() != y.Within()) return x.Within();
    return x.relative > y.relative;
  });
  std::string out;
  char line[320];
  std::snprintf(line, sizeof(line), "A = %s\nB = %s\n", run_a.c_str(), run_b.c_str());
  out += line;
  out += "inputs that differ (stages whose input hash changed):\n" + ChangedInputs(run_a, run_b);
  if (!only_a.empty()) out += "only in A (not compared): " + RunList(only_a) + "\n";
  if (!only_b.empty()) out += "only in B (not compared): " + RunList(only_b) + "\n";
  const std::size_t unchanged = static_cast<std::size_t>(
      std::count_if(changes.begin(), changes.end(), [](const Change& c) { return c.relative == 0.0; }));
  std::snprintf(line, sizeof(line), "%zu peaks compared over %zu runs, %zu changed, largest change first:\n",
                changes.size(), changes.size() / names.size(), changes.size() - unchanged);
  out += line;
  std::snprintf(line, sizeof(line), "%-4s %8s  %-16s %14s %14s %14s %9s  %s\n", "LC", "v_m/s", "peak", "A", "B",
                "B - A", "change", "beyond_curves");
  out += line;
  bool apart = false;
  for (const Change& c : changes) {
    if (c.relative == 0.0) continue;
    if (!c.Within() && !apart) {
      apart = true;
      out += "ranked apart: peaks resting on a table's linear extension in A or B (beyond_curves; not results of the "
             "model, see each run's summary.csv T_beyond_*):\n";
    }
    char change[32];
    if (c.a != 0.0) std::snprintf(change, sizeof(change), "%+8.2f%%", 100.0 * (c.b - c.a) / std::abs(c.a));
    else std::snprintf(change, sizeof(change), "%9s", "new");
    std::snprintf(line, sizeof(line), "%-4d %8.2f  %-16s %14.6g %14.6g %+14.6g %9s", c.load_case_id,
                  c.speed_m_per_s, names[c.peak].c_str(), c.a, c.b, c.b - c.a, change);
    out += line + (c.Within() ? std::string() : "  " + BeyondMark(c)) + "\n";
  }
  if (unchanged > 0) {
    std::snprintf(line, sizeof(line), "%zu peaks unchanged (identical values, not listed)\n", unchanged);
    out += line;
  }
  return out;
}

}  // namespace simchair
