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
std::string FitLinerStageInputHash(const Installation& installation);  // DeclaredInputHash of FitLinerStage()

// InputError for bad data (file, line, column, value), SolverError (nothing
// written) when the fit does not converge.
void RunFitLinerStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log);

}  // namespace simchair
