// Rainflow cycle counting of a load or stress history, ASTM E1049-85 (2017)
// section 5.4.4 ("Rainflow Counting"), the three-point method with a moving
// starting point S: ranges that contain S are counted as half cycles as they
// are closed off, and the residue left at the end of the history is counted as
// half cycles (step 6 of the standard). The standard's worked example
// (its Fig. 6 / Table 4) is a test (tests/characteristics/rainflow_count_test).
//
// The history is first reduced to its turning points (peaks and valleys; runs
// of equal values count once, end points are kept). Every counted cycle keeps
// its range (max - min, >= 0), mean ((max + min)/2), count (0.5 or 1) and the
// sample indices of its two reversals. O(n) time, O(turning points) memory.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace simchair {

struct RainflowCycle {
  double range = 0.0;            // peak - valley, same unit as the history
  double mean = 0.0;             // (peak + valley) / 2
  double count = 0.0;            // 1 (a closed cycle) or 0.5 (a half cycle)
  std::size_t first = 0, last = 0;  // sample indices of the two reversals, first < last
};

// Indices of the turning points of `history`: the first sample, every
// reversal and the last extreme (of a plateau, its first sample). Non-finite values are an InputError naming
// `where`, the index and the value.
std::vector<std::size_t> TurningPoints(std::span<const double> history, const std::string& where = "history");

// Every cycle of `history`, in the order the standard closes them (full and
// half cycles during the pass, then the residue's half cycles in time order).
// A history with fewer than two distinct values has no cycles.
// `residue_cycles`, when given, receives how many trailing entries are the
// residue (step 6).
std::vector<RainflowCycle> RainflowCount(std::span<const double> history, const std::string& where = "history",
                                         std::size_t* residue_cycles = nullptr);

// A closed (repeating) history: the samples are one period, the last followed
// by the first again. Counted, as ASTM E1049-85 5.4.4 advises for a repeated
// block, from its largest value round to it again, so that every cycle closes
// (no residue) and the count does not depend on where the period was cut.
// Reversal indices refer to `history`, modulo its length.
std::vector<RainflowCycle> RainflowCountClosed(std::span<const double> history, const std::string& where = "history");

// Cycles with the same range and mean merged (their counts added); sorted by
// range descending, then mean ascending. Reversal indices are those of the
// first cycle of each group.
std::vector<RainflowCycle> MergeEqualCycles(std::vector<RainflowCycle> cycles);

// Counts in `bins` equal range bins from 0 to `max_range` (the largest range
// when <= 0): element i holds the count of ranges in (i w, (i+1) w], w = max/bins
// (the first bin also takes range 0). For the histogram plots.
std::vector<double> RangeHistogram(const std::vector<RainflowCycle>& cycles, std::size_t bins,
                                   double max_range = 0.0);

}  // namespace simchair
