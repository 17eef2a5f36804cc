// The `simulate` stage: one passage of one load case at one rope speed (paper
// "Results of the Simulation Runs", Figs. 20-22), from the installation and
// the spring tables the other stages write (liner_moment.csv,
// hold_down_ring.csv, guide_ring_effective.csv).
//
// SimulatePassage is pure (no files, no global state, thread-safe): the
// pipeline runs load cases x speeds on threads and the benchmark times it.
// RunSimulateStage adds reading the tables and writing timeseries.csv,
// summary.json and the plots; it writes nothing unless the whole run succeeded.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/log.h"
#include "core/spring_table.h"
#include "dynamics/passage_integrator.h"
#include "dynamics/passage_summary.h"
#include "dynamics/table_coverage.h"
#include "dynamics/timeseries_file.h"
#include "dynamics/timeseries_table.h"

namespace simchair {

struct SimulateOptions {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  std::filesystem::path liner_table, hold_down_table, guide_ring_table;
  bool hold_down_ring_on = true, guide_ring_on = true;
  std::optional<double> lift_m, phi0_rad, beta0_rad, chi0_rad;
  std::optional<int> entry_swing_phases;                // default: [simulation] entry_swing_phases
  double output_interval_s = 0.0;                       // 0: [simulation] output_interval, else 1 ms
  std::optional<double> relative_tolerance, absolute_tolerance;  // default: [simulation], else the study's
  bool full_timeseries = false;                         // timeseries.csv: every sample, not every 10 ms
  TimeseriesFormat timeseries_format = TimeseriesFormat::kCsv;  // timeseries.csv, .csv.gz or .mat
  bool write_plots = true;                              // the SVGs (gnuplot) of RunSimulateStage
  bool accept_table_mismatch = false;  // use ring tables made for other installation values (made_for metadata)
  GnuplotSession* plotter = nullptr;                    // draws them; nullptr: a gnuplot of the run's own
};

// The spring tables of one run, already read (the rings' only when switched on).
struct PassageTables {
  std::optional<SpringTable> liner;       // phi_rad, M_Nm
  std::optional<SpringTable> hold_down;   // phi_rad, M_Nm
  std::optional<SpringTable> guide_ring;  // depth_m, F_h_N, F_v_N
  std::string liner_name = "liner_moment.csv", hold_down_name = "hold_down_ring.csv",
              guide_ring_name = "guide_ring_effective.csv";
};

PassageTables ReadPassageTables(const SimulateOptions& options);  // InputError naming the file

// InputError naming the table file, every made_for value that differs from
// the installation's, and the way out (core/table_provenance.h); nothing
// when options.accept_table_mismatch. RunSimulateStage calls it.
void CheckTablesFitInstallation(const Installation& installation, const SimulateOptions& options,
                                const PassageTables& tables);


struct PassageSimulation {
  PassageResult result;
  PassageSummary summary;
};

// Carrier model of a load case with the given tables (tests build tables by hand).
CarrierModel BuildCarrierModel(const Installation& installation, const LoadCase& load_case,
                               const SimulateOptions& options, const PassageTables& tables);

// Pure: simulates without touching files.
PassageSimulation SimulatePassage(const Installation& installation, const SimulateOptions& options,
                                  const PassageTables& tables);

// The installation values the stage reads, the table files' contents, the
// options and the version: the input_hash of its tables and summary.json. The
// time-series file format is not in it (the numbers are the same in each).
std::string SimulateStageInputHash(const Installation& installation, const SimulateOptions& options);
// The key `simchair run` keeps the stage under (stage.json): the input hash,
// with the time-series format when it is not csv (the stage's files differ).
std::string SimulateStageKey(const std::string& input_hash, TimeseriesFormat format);

// Reads the tables, simulates, writes out_dir/{timeseries.csv, summary.json,
// displacements.svg, joint_moment_y.svg, joint_moments.svg} (timeseries.csv.gz
// or timeseries.mat instead of timeseries.csv with options.timeseries_format).
PassageSummary RunSimulateStage(const Installation& installation, const SimulateOptions& options,
                                const std::filesystem::path& out_dir, const Log& log);


}  // namespace simchair
