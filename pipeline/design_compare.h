// `simchair compare DIR_A DIR_B [--out DIR] [--common-only]`: which design is
// better and why (issue 29; pipeline/run_comparison.h has the facts, their
// matching and ordering; pipeline/compare_report.h the report).
#pragma once

#include <filesystem>
#include <string>

#include "core/log.h"

namespace simchair {

struct CompareOptions {
  std::filesystem::path report_dir;  // empty: the terminal summary only
  bool common_only = false;          // compare the load cases and speeds both runs have
};

// The terminal summary; with a report directory also DIR/index.html (and its
// SVGs) and DIR/comparison.csv. InputError when a run is not finished, the
// runs' load cases or speeds differ (unless common_only) or they share none.
std::string CompareRuns(const std::filesystem::path& run_a, const std::filesystem::path& run_b,
                        const CompareOptions& options, const Log& log);

}  // namespace simchair
