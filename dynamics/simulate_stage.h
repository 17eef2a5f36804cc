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
#include "dynamics/table_coverage.h"
#include "dynamics/timeseries_file.h"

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

// The largest magnitude a quantity reached (its signed value), when and where.
struct PeakValue {
  std::string name;  // the timeseries column
  double value = 0.0;
  double t_s = 0.0;
  PassagePhase phase = PassagePhase::kStraightBefore;
  int entry_swing_phase = 0;  // in an envelope: the entry phase k (of N) whose passage gave it
};

// The worst case over the entry swing: N passages whose entry states lie on
// the free swing on the straight from phi0 at rest (amplitude |phi0 - phi at
// rest| about the rest angle) at the phases k / N of its period, k = 0 the
// load case's own passage. Each peak is the largest magnitude over the N.
// The sample grid of the envelope's phases k >= 1 (at least; a coarser
// [simulation] output_interval is kept): their samples only feed the peaks.
inline constexpr double kEnvelopeSampleInterval_s = 2e-3;

struct EntrySwingEnvelope {
  int phases = 0;
  double period_s = 0.0;                  // of the free swing on the straight (0: no swing)
  double phi_rest_rad = 0.0;              // rest angle on the straight (core StaticPoseOnStraightRope)
  double amplitude_rad = 0.0;             // |phi0 - phi_rest|
  std::vector<Eigen::Vector3d> q_entry, q_dot_entry;  // the N entry states
  std::vector<PeakValue> peaks;           // as PassageSummary::peaks
  PeakValue phi_min, phi_max, hold_down_moment_peak, guide_ring_force_peak;
  std::vector<TableExcursion> table_excursions;  // over all N: the furthest and longest per table
};

struct PassageSummary {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  Eigen::Vector3d q0 = Eigen::Vector3d::Zero();     // the initial state (rates zero) ...
  double t_initial_s = 0.0;                         // ... holds at this instant
  std::string initial_state = "entry";              // [simulation] initial_state
  std::string entry_switch;                         // "transition", "momentum" or "paper"
  double transition_length_m = 0.0;
  double t_entry_s = 0.0, t_exit_s = 0.0, duration_s = 0.0;
  std::vector<RateJump> rate_jumps;                 // at a sudden momentum switch
  std::optional<EntrySwingEnvelope> envelope;       // entry_swing_phases > 0
  std::vector<PeakValue> peaks;           // every load column, plus |C|, |M_C|
  PeakValue phi_min, phi_max;             // extreme side swing (signed minimum and maximum)
  std::vector<ContactInterval> contacts;
  std::vector<TableExcursion> table_excursions;  // tables the motion left (their extension acted)
  PeakValue hold_down_moment_peak;        // zero when never in contact
  PeakValue guide_ring_force_peak;        // |F| of the ring on the arm
  double mc_pin_axis_ratio = 0.0;         // max |M_Cx| / max |M_C| (zero to round-off)
  double ma_free_axes_ratio = 0.0;        // max(|M_A.y0|, |M_A.z1|) / max |M_A|
  IntegratorStatistics statistics;
  double relative_tolerance = 0.0, absolute_tolerance = 0.0;
  double compute_time_s = 0.0;
  std::string input_hash;

  const PeakValue& Peak(const std::string& name) const;  // throws std::out_of_range
};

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

// timeseries.csv is written at 6 significant digits (relative rounding
// <= 5e-6: 0.005 N in 1 kN, 0.3 microradian in 1 rad). The file is for plots
// and for reading by eye: the peaks in summary.json and summary.csv come
// from the integrator's dense output, not from these rows, and the fatigue
// stage counts cycles on every sample before rounding. The tables the
// passage rests on are known to a few per mille (rubber FE, liner fit), so
// more digits would only carry noise: 6 keep a full reference run under
// 30 MB (issue 15).
inline constexpr int kTimeseriesSignificantDigits = 6;

// A passage keeps at most this many samples (about 140 MB of timeseries.csv):
// more is refused as bad input, naming the output interval that would do.
inline constexpr long kMaximumTimeseriesRows = 200000;

// timeseries.csv holds one row per this interval by default (plus each
// column's peak sample and the last instant): a full reference run's 30
// passages wrote 164 MB at the 1 ms sampling. SimulateOptions::full_timeseries
// (--full-timeseries) writes every sample.
inline constexpr double kWrittenTimeseriesInterval_s = 0.01;

// The timeseries table (columns as documented in docs/dynamics.md): every
// `stride`-th sample, the last, and for stride > 1 each column's sample of
// largest magnitude.
SpringTable TimeseriesTable(const PassageResult& result, const TableMetadata& metadata, std::size_t stride = 1);
// The rows written by default: every stride-th, the last, and each column's
// largest magnitude (stride 1: all).
SpringTable EveryNthRowAndEachColumnsPeak(const SpringTable& table, std::size_t stride);
// Sets to 0 each component of a vector (columns P_x_U, P_y_U, P_z_U) smaller
// than 1e-9 of that vector's magnitude in the same row: the round-off of a
// component that vanishes by the model (M_C about the swing pin, M_A about
// the rope axis: ~1e-12 N m), which 6 printed digits would otherwise carry
// as 12 characters of noise per row.
void ZeroRoundOffComponents(SpringTable* table);
std::string SummaryJson(const PassageSummary& summary);

}  // namespace simchair
