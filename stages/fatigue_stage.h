// The fatigue stage of `simchair run` (issue 18): the rainflow cycles of the
// normal stress at each critical point of section A-A, one table per passage
// (simulate's section_cycles.csv), turned into damage by Miner's rule on the
// S-N curve of [fatigue] (characteristics/fatigue_damage.h, EN 1993-1-9), and
// summed over the load spectrum (share of passages per load case and speed,
// passages per hour, operating hours per year).
//
// Per passage and point: D = sum n_i / N(gamma_Ff gamma_Mf Delta_sigma_i).
// Per year and point:    D_a = P sum_k share_k D_k, P = passages/h x h/a.
// The governing point is the one with the largest D_a; the damage table, the
// years to D = 1 (1 / D_a) and the equivalent range Delta_sigma_E,2 over the
// design life are given there, per load case and speed and in total.
//
// Writes DIR/damage.csv (per spectrum entry), DIR/passage_damage.csv (every
// simulated passage, every point), DIR/fatigue.json (totals), DIR/section.html
// (the report's fragment) and DIR/rainflow_lc<N>.svg (range against count,
// log scale, per load case, one line per speed).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/log.h"
#include "core/spring_table.h"
#include "stages/stage_descriptor.h"

namespace simchair {

struct PassageCyclesFile {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  std::filesystem::path file;  // section_cycles.csv
};

// Version, [fatigue] as written (its canonical text) and every cycles file's
// content: [fatigue] changes rerun this stage alone; a section or passage
// change reaches it through the files simulate rewrote.
// Reads [fatigue], the section's name and notch factor, the load cases'
// descriptions and every passage's section_cycles.csv; writes the damage tables.
const StageDescriptor& FatigueStage();
struct FatigueStageInputs;
std::string FatigueStageInputHash(const FatigueStageInputs& inputs, const std::vector<PassageCyclesFile>& passages);
std::string FatigueStageInputHash(const Installation& installation, const std::vector<PassageCyclesFile>& passages);

// InputError naming the file or key for unreadable tables or a spectrum entry
// that was not simulated.
// Runs on its inputs value alone (stages/stage_inputs.h); the installation's
// form cuts that value and runs on it.
void RunFatigueStage(const FatigueStageInputs& inputs, const std::vector<PassageCyclesFile>& passages,
                     const std::filesystem::path& out_dir, GnuplotSession& plotter, const Log& log);
void RunFatigueStage(const Installation& installation, const std::vector<PassageCyclesFile>& passages,
                     const std::filesystem::path& out_dir, GnuplotSession& plotter, const Log& log);

// damage_per_passage (at the governing point) of each simulated passage, from
// DIR/passage_damage.csv, keyed by (load case, speed).
std::map<std::pair<int, double>, double> ReadPassageDamage(const std::filesystem::path& fatigue_dir);

// Appends the column damage_per_passage to summary.csv's table (0 for a row
// without a cycles file), when the fatigue stage ran.
void AppendDamageColumn(const std::filesystem::path& fatigue_dir, SpringTable* summary);

}  // namespace simchair
