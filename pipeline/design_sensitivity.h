// `simchair sensitivity FILE --out DIR` (issue 29): what the loads depend on.
// Each input of the installation's [sensitivity] table (or of the command
// line) is set to its low and then its high level, the others kept at the
// file's values (one at a time), and the chain rerun for every load case and
// speed through the sweep's machinery: the variant file is the sweep's
// (SweepPointInstallation) and stage results are shared through
// DIR/sensitivity/cache/<stage>/<input hash>/, so a level reruns only the
// stages that read its keys (a damping: the passages and fatigue; a rubber
// constant: rubber, combine, the passages and fatigue).
//
//   DIR/                          the run of the file as it is (its report gets the chart)
//   DIR/sensitivity/levels/<n>-<low|high>/installation.toml, run/
//   DIR/sensitivity/sensitivity.csv   per input and level: each governing quantity and its change (%)
//   DIR/sensitivity/tornado_<quantity>.svg, section.html (the report's fragment)
//
// Governing quantities (the largest over the load cases and speeds): peak
// |C| (N), |M_C| (N m), |M_Cy| (N m), von Mises stress at A-A (MPa); with
// [fatigue] the damage per year and the years to D = 1.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/log.h"

namespace simchair {

struct SensitivityLevel {
  std::size_t input = 0;        // index into the study's inputs
  bool high = false;            // else low
  std::vector<double> values;   // each key's value at this level
  std::string installation;     // the variant file's text
  std::string Name() const;     // "3-high"
};

struct SensitivityPlan {
  std::filesystem::path base_file;
  std::vector<SensitivityInput> inputs;
  std::vector<std::vector<double>> base_values;  // per input, per key: the file's value
  std::vector<SensitivityLevel> levels;          // low, high of each input in turn
};

// "KEY=LOW:HIGH" (absolute) or "KEY=xLOW:HIGH" (factors), from the command line.
SensitivityInput ParseSensitivityOption(const std::string& text);

// Every level's installation, made and validated before anything runs:
// InputError naming the entry (its `where`) for a key the file does not have,
// a key whose value is not a number, or a level the installation reader
// refuses (a value outside the key's valid range), with the reader's message.
SensitivityPlan PlanSensitivity(const std::filesystem::path& base_file, const std::vector<SensitivityInput>& inputs);

struct StudyQuantity {
  const char* column;   // sensitivity.csv column, SI unit in the name
  const char* label;    // for the chart
};
const std::vector<StudyQuantity>& StudyQuantities();

// The governing quantities of a finished run directory, in StudyQuantities()
// order (NaN for the fatigue ones without a fatigue stage).
std::vector<double> GoverningQuantities(const std::filesystem::path& run_dir);

struct SensitivityResult {
  std::vector<double> base;                  // StudyQuantities() of the file as it is
  std::vector<std::vector<double>> levels;   // per plan level (NaN where it failed)
  std::vector<std::string> failed;           // per plan level: "" or why its solver did not converge
  // The paper's statements that hold (pipeline/paper_statements.h), "3/3" or
  // "2/3 (not 7)": of the file as it is, and per level ("" where it failed).
  std::string base_statements;
  std::vector<std::string> level_statements;
  // Whether the governing peaks rest on computed curves (GoverningPeaksValidity):
  // of the file as it is, and per level ("" where it failed).
  std::string base_validity;
  std::vector<std::string> level_validity;
};

// "computed curves only" when the governing |C|, |M_C| and |M_Cy| of the run
// in `run_dir` come from computed curves alone; else, for each that does not,
// "|C| (LC6 12.00 m/s): on the steel (...)" (pipeline/peak_validity.h), so
// that a level's change is not read as the model's where it is a table's
// extension or the steel behind the rubber.
std::string GoverningPeaksValidity(const std::filesystem::path& run_dir);

// "3/3", "2/3 (not 7)" of the run in `run_dir` at the file's nominal speed.
std::string PaperStatementsHolding(const std::filesystem::path& run_dir, double nominal_speed_m_per_s);

// Runs the base and every level (each on `jobs` threads), then writes the
// study's table, charts and report fragment, and the base run's report. A
// level whose solver does not converge is recorded as such (no numbers, its
// message in the table and the report) and the others go on; then a
// SolverError names the levels that failed (exit 3).
SensitivityResult RunSensitivity(const SensitivityPlan& plan, const std::filesystem::path& out_dir, int jobs,
                                 const Log& log);

// One run of the study alone, for a Slurm array task (--level K): K = 0 the
// file as it is into DIR, K = 1 .. levels the plan's level K - 1; the same
// directories and shared cache as RunSensitivity, which afterwards reuses
// every stage and writes the outputs.
void RunSensitivityLevel(const SensitivityPlan& plan, std::size_t k, const std::filesystem::path& out_dir, int jobs,
                         const Log& log);

// The inputs ranked by their largest |change| (%) over the quantities (or of
// StudyQuantities()[quantity] alone, a tornado chart's order), largest first.
inline constexpr std::size_t kAllQuantities = static_cast<std::size_t>(-1);
std::vector<std::size_t> RankInputs(const SensitivityPlan& plan, const SensitivityResult& result,
                                    std::size_t quantity = kAllQuantities);

}  // namespace simchair
