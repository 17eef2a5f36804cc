// The `simchair fit-liner` stage: the liner's righting moment from the pull
// test (paper Eq. 2, Figs. 5-6), fitted with Ceres (liner_moment_fit.h) and
// tabulated at the installation's rope tension. Writes into out_dir:
//
//   liner_moment.csv  phi_rad, M_Nm, M_lo_Nm, M_hi_Nm (the 95 % band), over the
//                     measured phi range; M = righting moment of the liner on
//                     the grip about +y0 (negative for phi > 0). Metadata
//                     "out_of_range: linear_extension" says how to continue it.
//   liner_fit.json    model form, parameters, covariance, noise scale,
//                     residual RMS, down-weighted points, model-choice scores
//   liner_fit.svg     the points, the curves and the band (paper Fig. 6)
#pragma once

#include <filesystem>
#include <string>

#include "core/installation.h"
#include "core/log.h"
#include "stages/stage_descriptor.h"

namespace simchair {

// Reads rope.tension and the pull-test CSV and geometry TOML that [liner]
// names; writes liner_moment.csv.
const StageDescriptor& FitLinerStage();
struct FitLinerStageInputs;
std::string FitLinerStageInputHash(const FitLinerStageInputs& inputs);
std::string FitLinerStageInputHash(const Installation& installation);  // of FitLinerStageInputs::From(installation)

struct FitLinerOptions {
  // Fit although rope.tension lies far outside the pull test's tensions
  // (--allow-tension-extrapolation); the table and the report say so.
  bool allow_far_tension_extrapolation = false;
};

// How far beyond the pull test's tensions a fit may be used without
// --allow-tension-extrapolation: rope.tension within [min / 1.25, 1.25 max]
// of the series' tensions (within the range itself nothing is said; between
// it and this factor, a warning and the table's tension_extrapolated entry).
inline constexpr double kFarTensionExtrapolationFactor = 1.25;

// InputError naming the pull-test file, its tensions and rope.tension when
// the fit would be extrapolated far in tension (above), unless allowed.
// Needs no fit: `check` and `run` make it before any stage.
void CheckLinerTensionRange(const FitLinerStageInputs& inputs, bool allow_far_extrapolation);
void CheckLinerTensionRange(const Installation& installation, bool allow_far_extrapolation);

// InputError for bad data (file, line, column, value), for a tension far
// outside the pull test's (CheckLinerTensionRange) and for a fitted curve
// that is no righting moment (M > 0 for phi > 0: a pull test whose F_pull
// sign is flipped), naming the pull-test file; SolverError (nothing written)
// when the fit does not converge.
// Runs on its inputs value alone (stages/stage_inputs.h); the installation's
// form cuts that value and runs on it.
void RunFitLinerStage(const FitLinerStageInputs& inputs, const std::filesystem::path& out_dir, const Log& log,
                      const FitLinerOptions& options = {});
void RunFitLinerStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log,
                      const FitLinerOptions& options = {});

}  // namespace simchair
