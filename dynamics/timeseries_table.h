// The columns and rows of timeseries.csv (docs/dynamics.md "simulate"): one
// column per quantity of a passage sample, with its unit in the name, and
// the rows written by default (every 10 ms, each column's peak, the last).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/spring_table.h"
#include "dynamics/passage_integrator.h"

namespace simchair {

struct TimeseriesColumn {
  const char* name;
  std::function<double(const PassageSample&)> get;
  bool is_load;  // gets a peak in the summary
};

// In the file's order.
const std::vector<TimeseriesColumn>& TimeseriesColumns();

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

}  // namespace simchair
