// The report of `simchair compare A B --out DIR` (issue 29): DIR/index.html
// (one page, the verdict at the top; the inputs that differ, key by key; the
// governing case of |C|, |M_C|, the von Mises stress at A-A and the fatigue
// life; every load case and speed by the size of its change; the ring
// contacts; the validity of the peaks), its pictures DIR/overlay_*.svg (the
// governing passage's phi, |M_C| and ring loads against time, A and B
// overlaid; drawn by gnuplot as report.cpp draws) and DIR/comparison.csv (one
// row per load case and speed, both designs' values in SI units).
#pragma once

#include <filesystem>
#include <string>

#include "core/log.h"
#include "pipeline/run_comparison.h"

namespace simchair {

// Returns the path of index.html; every file written atomically.
std::filesystem::path WriteCompareReport(const RunComparison& comparison, const std::filesystem::path& out_dir,
                                         const Log& log);

// DIR/overlay_*.svg of the governing passage of |C| and their figures' HTML.
std::string OverlayFigures(const RunComparison& comparison, const std::filesystem::path& out_dir, const Log& log);

// DIR/comparison.csv alone (the report's table, for tools).
std::filesystem::path WriteComparisonTable(const RunComparison& comparison, const std::filesystem::path& out_dir);

}  // namespace simchair
