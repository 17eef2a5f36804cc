// summary.csv: one row per load case and speed with the peak loads on the grip
// and where in the passage each occurred, read from each simulate run's
// summary.json so that both files always agree.
//
// Columns: load_case_id, speed_m_per_s, then for every peak P in
// SummaryPeakNames(): P (the signed value of largest magnitude), P_t_s (when)
// and P_phase (1 = straight before, 2 = on the wheel, 3 = straight after,
// 0 = no contact: a ring that was never touched),
// P_entry_phase_deg (the entry-swing phase whose passage gave it; 0 for a
// single passage), P_within_curves (1: from computed curves only; 0: its
// passage had left a table by the peak's instant); entry_swing_phases says
// which: 0 = the single passage from the load case's entry state, N = the
// envelope over N entry-swing phases; within_curves (1: every peak of the row
// from computed curves only, 0: the row rests on a table's extension).
// Then, per table T in SummaryTableNames(), T_beyond_<unit> and
// T_beyond_time_s (how far past its computed range the motion went and how
// long the table's linear extension acted; 0 = never), and the hold-down
// insert's depth reached and computed when it went beyond. Then (issue 26)
// P_on_steel per peak (1: its passage had reached a ring's steel by then, the
// force past the rubber the steel's, a modelled force) and
// hold_down_ring_on_steel_m, guide_ring_on_steel_m (how far past the rubber).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/spring_table.h"

namespace simchair {

// The peaks of summary.csv (units in the names): |C|, the joint moments, the
// section forces at A-A, the ring loads, the extreme side swing.
const std::vector<std::string>& SummaryPeakNames();

// Phase of a ring peak that never happened (the ring was not touched).
inline constexpr int kNoContactPhase = 0;

// summary.csv's digits: as many as a peak has (the integrator's relative
// tolerance is 1e-7), so that times on the 1 ms output grid read 4.201, not
// 4.2010000000000005; summary.json keeps every peak to the last bit.
inline constexpr int kSummarySignificantDigits = 7;

struct PeakEntry {
  double value = 0.0;
  double t_s = 0.0;
  int phase = 0;
  double entry_phase_deg = 0.0;
  bool within_curves = true;  // false: its passage had left a table by then (which: the row's T_beyond_*)
  bool on_steel = false;      // its passage had reached a ring's steel by then (issue 26; the row's *_on_steel_m)
};

// How far and for how long a run's motion went past each table's computed
// range (its linear extension acted): argument units (rad for the liner and
// the hold-down ring's phi, m for the guide ring's depth), 0 = inside.
struct TableBeyond {
  double beyond_by = 0.0;
  double duration_s = 0.0;
};
const std::vector<std::string>& SummaryTableNames();  // liner, hold_down_ring, guide_ring

struct SummaryRow {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  int entry_swing_phases = 0;    // 0: single passage; N: envelope over N entry-swing phases
  std::vector<PeakEntry> peaks;  // in SummaryPeakNames() order
  std::vector<TableBeyond> beyond = std::vector<TableBeyond>(4);  // in SummaryTableNames() order
  double hold_down_insert_depth_reached_m = 0.0, hold_down_insert_depth_computed_m = 0.0;  // when beyond
  // How far past the rubber's deepest computed depth onto each ring's steel
  // the depth went (m; 0 = never): hold-down ring, guide ring (issue 26).
  double hold_down_ring_on_steel_m = 0.0, guide_ring_on_steel_m = 0.0;
  bool AnyOnSteel() const { return hold_down_ring_on_steel_m > 0.0 || guide_ring_on_steel_m > 0.0; }
  bool AnyTableBeyond() const;
  bool WithinCurves() const { return !AnyTableBeyond(); }  // every peak from computed curves only
};

// Reads one simulate run's summary.json (InputError naming the file and key).
SummaryRow ReadSummaryRow(const std::filesystem::path& summary_json);

SpringTable SummaryTable(const std::vector<SummaryRow>& rows, const TableMetadata& metadata);

// "LC6 at 2.80 m/s: hold_down_ring" for each row that left a table (issue 27).
std::vector<std::string> PassagesBeyondCurves(const std::vector<SummaryRow>& rows);
std::vector<SummaryRow> ReadSummaryTable(const std::filesystem::path& summary_csv);

}  // namespace simchair
