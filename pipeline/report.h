// DIR/report/index.html: one self-contained page (no network; pictures are
// embedded SVG data URIs drawn by gnuplot) with the characteristic curves
// (paper Figs. 6, 9, 12, 13), the time histories per load case (Figs. 20-22)
// at the nominal speed, the peak-load table with the worst case marked, and
// the inputs it came from.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/log.h"
#include "pipeline/peak_summary.h"

namespace simchair {

// Returns the path of index.html. The worst case is the run with the largest
// resultant joint moment at C (|M_C|, the load that bends the grip). Its
// one picture of its own is drawn by `plotter`.
// `notes`: what the run did of its own accord (issue 26: the rubber curves it
// extended), listed under the peak table.
std::filesystem::path WriteReport(const Installation& installation, const std::filesystem::path& run_dir,
                                  const std::vector<SummaryRow>& rows, GnuplotSession& plotter,
                                  const std::vector<std::string>& notes = {});

// Marks a report of an earlier run stale, for the time a new run into its
// directory is under way (and after it, if it fails): a banner at the top of
// the page naming DIR/run-incomplete.txt; the rest of the page stays as it
// was. Nothing if there is no report; the next report replaces it whole.
void MarkReportStale(const std::filesystem::path& index_html);

// Index of the worst row by that measure.
std::size_t WorstCase(const std::vector<SummaryRow>& rows);

}  // namespace simchair
