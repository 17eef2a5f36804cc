#include "pipeline/peak_validity.h"

#include <cmath>
#include <cstdio>

namespace simchair {

std::string PeakValidity(const SummaryRow& row, std::size_t peak) {
  if (peak >= row.peaks.size()) return "not recorded";
  return row.peaks[peak].within_curves ? "computed curves only" : "on a table's extension (" + PassageTablesLeft(row) + ")";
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
