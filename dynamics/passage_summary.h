// The summary of one passage (summary.json, summary.csv; paper "Results of
// the Simulation Runs"): each load column's peak -- its largest magnitude,
// when and in which phase -- with |C|, |M_C|, |M_A|, the extreme side swings,
// the ring contacts and the tables the motion left; and the worst case over
// the entry swing (docs/dynamics.md "Entry-swing envelope").
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/passage_integrator.h"
#include "dynamics/table_coverage.h"

namespace simchair {

// The largest magnitude a quantity reached (its signed value), when and where.
struct PeakValue {
  std::string name;  // the timeseries column
  double value = 0.0;
  double t_s = 0.0;
  PassagePhase phase = PassagePhase::kStraightBefore;
  int entry_swing_phase = 0;  // in an envelope: the entry phase k (of N) whose passage gave it
  // Validity (issue 27): the tables whose computed range the passage had left
  // by the peak's instant (table_coverage.h; their extension, not a computed
  // curve, acted before it and moved the motion that led to the peak). Empty:
  // the peak came from computed curves only.
  std::vector<std::string> tables_left = {};
  // Issue 26: the rings whose steel the passage had reached by then (the
  // force past the rubber's deepest computed depth is the steel's: modelled,
  // not an extension; table_coverage.h TableExcursion::on_steel).
  std::vector<std::string> on_steel = {};
  bool WithinCurves() const { return tables_left.empty(); }
  bool OnSteel() const { return !on_steel.empty(); }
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

// The peaks of every load column of the timeseries (timeseries_table.h), over
// the samples and the event instants of the result.
PassageSummary Summarize(const PassageResult& result);

// Marks each peak of the summary with the tables its passage had left by the
// peak's instant (PeakValue::tables_left), from summary->table_excursions.
void MarkTablesLeft(PassageSummary* summary);

// Whether every peak of the passage (of the envelope, when there is one)
// came from computed curves only: no table excursion at all (reaching a
// ring's steel is not one: it is reported as on the steel).
bool WithinCurves(const PassageSummary& summary);

// Takes phase k's peaks (and its table excursions) into the envelope: each
// peak the larger in magnitude, with the phase that gave it.
void AddToEnvelope(EntrySwingEnvelope* envelope, const PassageSummary& summary, int k);

// summary.json's text.
std::string SummaryJson(const PassageSummary& summary);

}  // namespace simchair
