// `simchair run` extends a rubber curve itself (issue 26): when a passage
// pressed a ring past its rubber's deepest computed depth (on the steel,
// characteristics/steel_takeover.h) and the rubber FE stopped there only
// because that was the depth asked for (max_depth_fraction below
// kMaximumExtendedDepthFraction), the run asks for a deeper curve -- the
// installation with a larger [hold_down_ring.model] or
// [guide_ring.cushion.model] max_depth_fraction -- reruns the rubber stage,
// combine and every passage (they all read the new tables), and says so in
// the log and the report. At most kMaximumRubberExtensions rounds; a rerun the
// rubber cannot reach (the FE stops at a physical limit) keeps the previous
// curves, on the steel past them, with a warning, and the next round asks for
// half as much more.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/log.h"
#include "pipeline/peak_summary.h"

namespace simchair {

// Deepest fraction of its thickness the run asks a rubber model for (the
// reader's limit is 0.9, exclusive), and how many times it asks.
inline constexpr double kMaximumExtendedDepthFraction = 0.85;
inline constexpr int kMaximumRubberExtensions = 2;

struct RubberExtension {
  std::string model_key;  // "hold_down_ring.model" or "guide_ring.cushion.model"
  double from_fraction = 0.0, to_fraction = 0.0;
  std::string why;        // "LC6 at 2.80 m/s: 1.2 mm past the rubber's 10 mm"
};

// The models to ask deeper for the passages of `rows` on the steel; empty:
// none on the steel, or each such ring's model already at the maximum.
std::vector<RubberExtension> RubberExtensionsNeeded(const Installation& installation,
                                                    const std::vector<SummaryRow>& rows);

// The installation with the extensions' depth fractions (its file re-read
// with the keys set; InputError when it has no file).
Installation ExtendedInstallation(const Installation& installation, const std::vector<RubberExtension>& extensions);

// "hold_down_ring.model.max_depth_fraction 0.4 -> 0.7 (LC6 at 2.80 m/s: ...)".
std::string DescribeExtension(const RubberExtension& extension);

// Runs `run_stages` on the installation, then on deeper ones while passages
// are on the steel of a rubber that could go deeper (see above). `run_stages`
// gets the notes for the report (the extensions so far) and returns the
// run's summary rows. `record_file` (DIR/rubber_extensions.txt) keeps the
// extensions made for this installation's rubber, so that the next run of
// the same file starts from them (its stages reused) instead of again from
// the fraction in the file; removed when the rubber's inputs change.
std::vector<SummaryRow> RunExtendingRubber(
    const Installation& installation,
    const std::function<std::vector<SummaryRow>(const Installation&, const std::vector<std::string>& notes)>& run_stages,
    const Log& log, const std::filesystem::path& record_file, std::vector<std::string>* notes);

}  // namespace simchair
