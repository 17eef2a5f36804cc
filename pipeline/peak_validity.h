// Whether a peak of a run rests on computed curves alone or on a table's
// linear extension, as `simchair compare` shows it (issue 29). The one place
// compare reads it: per peak it is summary.csv's P_within_curves (issue 27:
// false once the passage had left a table by the peak's instant), with the
// passage's own record -- which tables its motion left, how far and for how
// long (summary.csv's *_beyond columns) -- beside it.
#pragma once

#include <cstddef>
#include <string>

#include "pipeline/peak_summary.h"

namespace simchair {

// Of the peak SummaryPeakNames()[peak] of the row.
std::string PeakValidity(const SummaryRow& row, std::size_t peak);

// "computed curves only" or "left guide_ring by 3.1 mm for 0.021 s; ..."
std::string PassageTablesLeft(const SummaryRow& row);

}  // namespace simchair
