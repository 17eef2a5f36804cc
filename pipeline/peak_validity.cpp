#include "pipeline/peak_validity.h"

#include <cmath>
#include <cstdio>

namespace simchair {

std::string PeakValidity(const SummaryRow& row, std::size_t peak) {
  if (peak >= row.peaks.size()) return "not recorded";
  if (!row.peaks[peak].within_curves) return "on a table's extension (" + PassageTablesLeft(row) + ")";
  if (!row.peaks[peak].on_steel) return "computed curves only";
  // Past the rubber the force is the ring's steel: a modelled force (issue 26).
  std::string out = "on the steel (";
  char text[120];
  if (row.hold_down_ring_on_steel_m > 0.0) {
    std::snprintf(text, sizeof text, "hold_down_ring %.3g mm past its rubber", 1e3 * row.hold_down_ring_on_steel_m);
    out += text;
  }
  if (row.guide_ring_on_steel_m > 0.0) {
    std::snprintf(text, sizeof text, "%sguide_ring %.3g mm past its rubber", row.hold_down_ring_on_steel_m > 0.0 ? "; " : "",
                  1e3 * row.guide_ring_on_steel_m);
    out += text;
  }
  return out + ")";
}

std::string PassageTablesLeft(const SummaryRow& row) {
  if (!row.AnyTableBeyond()) return "computed curves only";
  std::string out;
  const auto& tables = SummaryTableNames();
  for (std::size_t t = 0; t < tables.size() && t < row.beyond.size(); ++t) {
    const TableBeyond& b = row.beyond[t];
    if (!(b.beyond_by > 0.0)) continue;
    char text[160];
    if (tables[t] == "liner")
      std::snprintf(text, sizeof(text), "left %s by %.3g deg for %.3g s", tables[t].c_str(), b.beyond_by * 180.0 / M_PI,
                    b.duration_s);
    else
      std::snprintf(text, sizeof(text), "left %s by %.3g mm for %.3g s", tables[t].c_str(), 1e3 * b.beyond_by,
                    b.duration_s);
    out += (out.empty() ? "" : "; ") + std::string(text);
  }
  return out;
}

}  // namespace simchair
