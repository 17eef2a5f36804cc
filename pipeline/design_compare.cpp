#include "pipeline/design_compare.h"

#include "pipeline/compare_report.h"
#include "pipeline/run_comparison.h"

namespace simchair {

std::string CompareRuns(const std::filesystem::path& run_a, const std::filesystem::path& run_b,
                        const CompareOptions& options, const Log& log) {
  const RunComparison comparison = CompareRunDirectories(run_a, run_b, options.common_only);
  std::string text = ComparisonText(comparison);
  if (!options.report_dir.empty()) {
    const std::filesystem::path index = WriteCompareReport(comparison, options.report_dir, log);
    text += "report: " + index.string() + "\n";
  }
  return text;
}

}  // namespace simchair
