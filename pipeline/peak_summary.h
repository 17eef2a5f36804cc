// summary.csv: one row per load case and speed with the peak loads on the grip
// and where in the passage each occurred, read from each simulate run's
// summary.json so that both files always agree.
//
// Columns: load_case_id, speed_m_per_s, then for every peak P in
// SummaryPeakNames(): P (the signed value of largest magnitude), P_t_s (when)
// and P_phase (1 = straight before, 2 = on the wheel, 3 = straight after),
// P_entry_phase_deg (the entry-swing phase whose passage gave it; 0 for a
// single passage); entry_swing_phases says which: 0 = the single passage from
// the load case's entry state, N = the envelope over N entry-swing phases.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/spring_table.h"

namespace simchair {

// The peaks of summary.csv (units in the names): |C|, the joint moments, the
// section forces at A-A, the ring loads, the extreme side swing.
const std::vector<std::string>& SummaryPeakNames();

struct PeakEntry {
  double value = 0.0;
  double t_s = 0.0;
  int phase = 0;
  double entry_phase_deg = 0.0;
};

struct SummaryRow {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  int entry_swing_phases = 0;    // 0: single passage; N: envelope over N entry-swing phases
  std::vector<PeakEntry> peaks;  // in SummaryPeakNames() order
};

// Reads one simulate run's summary.json (InputError naming the file and key).
SummaryRow ReadSummaryRow(const std::filesystem::path& summary_json);

SpringTable SummaryTable(const std::vector<SummaryRow>& rows, const TableMetadata& metadata);
std::vector<SummaryRow> ReadSummaryTable(const std::filesystem::path& summary_csv);

}  // namespace simchair
