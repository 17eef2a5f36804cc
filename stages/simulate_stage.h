// The `simulate` stage: one passage (dynamics/passage_simulation.h) of one
// load case at one rope speed, from the installation and the spring tables
// the other stages write (liner_moment.csv, hold_down_ring.csv,
// guide_ring_effective_offsets.csv). RunSimulateStage reads and checks the
// tables, simulates and writes timeseries.csv, summary.json and the plots; it
// writes nothing unless the whole run succeeded.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/log.h"
#include "core/parameter_fields.h"
#include "core/table_provenance.h"
#include "dynamics/passage_parameters.h"
#include "core/spring_table.h"
#include "dynamics/passage_simulation.h"
#include "dynamics/table_coverage.h"
#include "stages/stage_descriptor.h"
#include "stages/stage_inputs.h"
#include "stages/timeseries_file.h"
#include "dynamics/timeseries_table.h"

namespace simchair {

// The stage's options: the passage's (dynamics/passage_simulation.h) and
// where its tables come from and what it writes.
struct SimulateOptions : PassageOptions {
  std::filesystem::path liner_table, hold_down_table, guide_ring_table;
  bool full_timeseries = false;                         // timeseries.csv: every sample, not every 10 ms
  TimeseriesFormat timeseries_format = TimeseriesFormat::kCsv;  // timeseries.csv, .csv.gz or .mat
  bool write_plots = true;                              // the SVGs (gnuplot) of RunSimulateStage
  bool accept_table_mismatch = false;  // use ring tables made for other installation values (made_for metadata)
  GnuplotSession* plotter = nullptr;                    // draws them; nullptr: a gnuplot of the run's own
};

// The options' field list (core/parameter_fields.h): every field that
// changes what the stage writes is in its input hash, the tables by their
// contents (a ring's only while it is on). Not in it: the time-series file
// format (the numbers are the same in each; SimulateStageKey) and the plotter.
template <class P, class V>
  requires ParameterOf<P, SimulateOptions>
void VisitFields(P& p, V&& v) {
  v("load_case_id", p.load_case_id), v("speed", p.speed_m_per_s);
  v("hold_down_ring_on", p.hold_down_ring_on), v("guide_ring_on", p.guide_ring_on);
  v("lift", p.lift_m), v("phi0", p.phi0_rad), v("beta0", p.beta0_rad), v("chi0", p.chi0_rad);
  v("entry_swing_phases", p.entry_swing_phases), v("output_interval", p.output_interval_s);
  v("relative_tolerance", p.relative_tolerance), v("absolute_tolerance", p.absolute_tolerance);
  v("refuse_contact_inside_ring_at_entry", p.refuse_contact_inside_ring_at_entry);
  v("liner_table", p.liner_table);
  if (p.hold_down_ring_on) v("hold_down_table", p.hold_down_table);
  if (p.guide_ring_on) v("guide_ring_table", p.guide_ring_table);
  v("full_timeseries", p.full_timeseries), v("accept_table_mismatch", p.accept_table_mismatch);
  // The pictures are part of the stage's output: `simchair run` draws them at
  // the speed closest to rope.speed, so a new nominal speed redraws.
  v("write_plots", p.write_plots);
}

PassageTables ReadPassageTables(const SimulateOptions& options);  // InputError naming the file

// InputError naming the table file, every made_for value that differs from
// the installation's, and the way out (core/table_provenance.h); nothing
// when options.accept_table_mismatch. RunSimulateStage calls it.
void CheckTablesFitInstallation(const Installation& installation, const SimulateOptions& options,
                                const PassageTables& tables);

// What the stage knows of the stages whose tables it reads, cut from the
// installation beside its inputs value: what those tables must say they were
// made for (core/table_provenance.h), and the file, for the message. Not in
// its hash: a mismatch refuses the tables, it changes no number.
struct SimulateUpstream {
  TableProvenance liner_made_for, hold_down_made_for, guide_ring_made_for;
  std::filesystem::path source;
  static SimulateUpstream From(const Installation& installation);
};
void CheckTablesFitInstallation(const SimulateUpstream& upstream, const SimulateOptions& options,
                                const PassageTables& tables);


// Reads the carrier, the path, the rings' places and the load case run, and
// the three tables; writes the time series, summary.json, section_cycles.csv.
const StageDescriptor& SimulateStage();
// DeclaredInputHash of SimulateStage() for this load case, with the tables'
// contents and the options: the input_hash of its tables and summary.json.
// The time-series file format is not in it (the numbers are the same in each).
std::string SimulateStageInputHash(const SimulateStageInputs& inputs, const SimulateOptions& options);
std::string SimulateStageInputHash(const Installation& installation, const SimulateOptions& options);
// The key `simchair run` keeps the stage under (stage.json): the input hash,
// with the time-series format when it is not csv (the stage's files differ).
std::string SimulateStageKey(const std::string& input_hash, TimeseriesFormat format);

// The folder of one passage in the simulate stage's, e.g. "lc6_v2.60".
std::string SimulateRunName(int load_case_id, double speed_m_per_s);

// Reads the tables, simulates, writes out_dir/{timeseries.csv, summary.json,
// displacements.svg, joint_moment_y.svg, joint_moments.svg} (timeseries.csv.gz
// or timeseries.mat instead of timeseries.csv with options.timeseries_format).
// Runs on its inputs value and upstream alone (stages/stage_inputs.h); the
// installation's form cuts both for options.load_case_id and runs on them.
PassageSummary RunSimulateStage(const SimulateStageInputs& inputs, const SimulateUpstream& upstream,
                                const SimulateOptions& options, const std::filesystem::path& out_dir, const Log& log);
PassageSummary RunSimulateStage(const Installation& installation, const SimulateOptions& options,
                                const std::filesystem::path& out_dir, const Log& log);


}  // namespace simchair
