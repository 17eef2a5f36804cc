// Where a passage left the computed range of a spring table (issue 14,
// "curves that cover the motion"). The rings' and the liner's tables carry
// an out_of_range policy; under "linear" the force law past the last row is
// the end slope continued, a number nobody computed. This counts, per table,
// how far and for how long the motion went there, so that summary.json,
// summary.csv and the report can say so instead of printing the extension's
// loads as if they were the model's.
//
// A table is "in use" where its force acts: the liner on the wheel, the
// hold-down ring and the guide ring while in contact. Counted on the output
// samples (times on the output grid) and the boundary samples (extremes at
// events), so the furthest excursion is exact to the integrator's output and
// the duration to one output interval.
#pragma once

#include <string>
#include <vector>

#include "dynamics/carrier_equations_of_motion.h"
#include "dynamics/passage_integrator.h"

namespace simchair {

struct TableExcursion {
  std::string table;           // "liner", "hold_down_ring", "guide_ring", "guide_ring_offset"
  std::string argument;        // the table's argument column: "phi_rad", "depth_m", "offset_m"
  double x_min = 0.0, x_max = 0.0;  // the computed range
  double reached = 0.0;        // the argument furthest outside it
  double beyond_by = 0.0;      // how far outside (argument units, > 0)
  double t_first_s = 0.0;      // first sample outside
  double duration_s = 0.0;     // output samples outside x output interval
  // The hold-down ring's insert depth reached and the table's deepest row, in
  // m (0 for the other tables; the same as reached and x_max since the
  // insert's own force-depth curve is the table).
  double depth_reached_m = 0.0, depth_computed_m = 0.0;
  // Issue 26: not an excursion but the rings' steel taking over -- the depth
  // went past the rubber's deepest computed depth (x_max: combine's
  // steel_from_depth_m) onto the steel continuation, a modelled force
  // (characteristics/steel_takeover.h). beyond_by: how far past, m.
  bool on_steel = false;
};

// The tables the passage left, in the order liner, hold-down ring, guide ring
// (its depth, then its approach offset; none: every argument stayed inside
// its table), then the rings whose steel it reached (on_steel: hold-down
// ring, guide ring). A ring table that declares steel_from_depth_m continues
// with the steel's line past its last row too: never "left" in depth.
std::vector<TableExcursion> TableExcursions(const CarrierModel& model, const PassageResult& result,
                                            double output_interval_s);

}  // namespace simchair
