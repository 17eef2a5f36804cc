// `simchair compare A B` (issue 29): which of two designs is better and why.
// Both run directories are read into the facts the answer needs -- per load
// case and speed the peaks of summary.csv, the peak von Mises stress at A-A,
// the damage of one passage, the ring contacts (time in contact, depth,
// peak load); per run the fatigue life (fatigue/fatigue.json) and the inputs
// it was run with (pipeline/run_inputs.h) -- and matched case by case.
//
// The governing case of a quantity is the load case and speed of its largest
// magnitude. The cases are ordered by the size of their change in the
// governing quantities, each change taken absolutely in its unit and divided
// by design A's governing value of that quantity (so 1 kN of |C| on a 27 kN
// governing |C| weighs as 3.7 % of it, whatever the case's own value): a
// sign flip of a small value does not lead.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/peak_summary.h"
#include "pipeline/run_inputs.h"

namespace simchair {

// A ring's contact over one passage. depth_m is NaN where the time series
// does not record it (the hold-down insert's depth).
struct RingContact {
  double time_s = 0.0;     // total time in contact
  double depth_m = 0.0;    // largest depth
  double peak = 0.0;       // largest load: N (guide ring |F|) or N m (hold-down moment)
};

struct PassageFacts {
  SummaryRow row;
  std::filesystem::path dir;       // DIR/simulate/lcN_vV
  double stress_AA_MPa = 0.0;      // peak von Mises at A-A (NaN: no [grip.section_aa])
  double damage_per_passage = 0.0; // NaN: no fatigue stage
  RingContact hold_down, guide_ring;
};

struct DesignFacts {
  std::filesystem::path dir;
  std::vector<PassageFacts> passages;      // in summary.csv order
  double damage_per_year = 0.0;            // NaN: no fatigue stage
  double years_to_damage_1 = 0.0;          // NaN: no fatigue stage; inf: no damage
  std::string fatigue_governs;             // "LC6 2.60 m/s (70 % of the damage)": the spectrum entry of most damage
  std::optional<std::vector<RunInput>> inputs;  // nullopt: not recorded (older run)
};

// The governing quantities of a passage, in the order the report gives them.
enum class Governing { kC, kMC, kStressAA };
inline constexpr Governing kGoverningQuantities[] = {Governing::kC, Governing::kMC, Governing::kStressAA};
struct GoverningInfo {
  const char* label;   // "|C|"
  const char* unit;    // displayed unit, "kN"
  double scale;        // SI value x scale = displayed value
  const char* column;  // comparison.csv column stem, SI unit in its name
};
GoverningInfo Describe(Governing q);
double Value(const PassageFacts& p, Governing q);  // SI, |value|

struct CaseChange {
  std::size_t a = 0, b = 0;  // indices into DesignFacts::passages
  double weight = 0.0;       // max over quantities |B - A| / A's governing value
  bool within_curves = true; // both passages from computed curves only (summary.csv within_curves)
};


struct RunComparison {
  DesignFacts a, b;
  bool inputs_recorded = false;              // both runs keep their installation
  std::vector<InputDifference> differences;  // when recorded
  std::vector<CaseChange> cases;             // largest change first
  std::string only_a, only_b;                // cases of one run alone (compared with --common-only)
  std::size_t Governs(const DesignFacts& d, Governing q) const;  // index of the passage of largest value
};

// Which run's passage rests on a table's extension: "", "A", "B" or "A B".
std::string BeyondMark(const RunComparison& c, const CaseChange& change);

DesignFacts ReadDesignFacts(const std::filesystem::path& run_dir);

// InputError (exit 2) when a directory is not a finished run, or -- unless
// `common_only` -- when the runs have different load cases or speeds, naming
// those of each run alone; with it, when they share none.
RunComparison CompareRunDirectories(const std::filesystem::path& run_a, const std::filesystem::path& run_b,
                                    bool common_only);

// Whether any peak of any case, or the fatigue life, differs.
bool AnyChange(const RunComparison& c);

// One line: what B does to the governing |C| and the fatigue life.
std::string Verdict(const RunComparison& c);

// The terminal summary: verdict, inputs that differ, governing case, the cases
// by change, the peaks that changed.
std::string ComparisonText(const RunComparison& c);

// "LC6 2.80 m/s"
std::string CaseName(const SummaryRow& row);
// "447.2 years", "unlimited (no damaging cycle)", "not assessed"
std::string YearsText(double years);
// Which ring's contact changed most from a to b (its peak load or time in
// contact, relative to the larger), or that neither did; and that with both
// rings' contact time, depth and peak load.
std::string ContactCause(const PassageFacts& a, const PassageFacts& b);
std::string ContactText(const PassageFacts& a, const PassageFacts& b);

}  // namespace simchair
