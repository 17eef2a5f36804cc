// `simchair fit-liner FILE --out DIR`: the liner's righting moment from the
// pull test (paper Eq. 2, Figs. 5-6), stages/fit_liner_stage.h.
#include <memory>
#include <string>

#include "stages/fit_liner_stage.h"
#include "core/installation.h"
#include "pipeline/command.h"

namespace simchair {

Command RegisterFitLinerCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand("fit-liner", "fit the liner moment curve to the pull test (paper Eq. 2) with Ceres");
  app->footer(
      "Reads [liner] pulltest (CSV: series,rope_tension_N,F_pull_N,gamma_deg,phi_deg,beta_deg) and\n"
      "pulltest_geometry (TOML: G1 r1 phi1_deg G2 r2 phi2_deg G3 r2p phi2s_deg r3 r3p l; N, m, deg),\n"
      "and rope.tension (N). Fits M(phi, T) with a robust (Cauchy) loss, chooses the model form by\n"
      "cross-validation and writes into DIR:\n"
      "  liner_moment.csv  phi_rad, M_Nm, M_lo_Nm, M_hi_Nm at rope.tension: the liner's righting\n"
      "                    moment on the grip about the rope axis (negative for phi > 0), 95 % band\n"
      "  liner_fit.json    model form, parameters, covariance, residual RMS (N m), down-weighted points\n"
      "  liner_fit.svg     measured points, fitted curves and band (paper Fig. 6)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  app->add_option("FILE", *file, kInstallationFileHelp)->required();
  app->add_option("--out", *out, "output directory (created if needed)")->required();
  auto options = std::make_shared<FitLinerOptions>();
  app->add_flag("--allow-tension-extrapolation", options->allow_far_tension_extrapolation,
                kAllowTensionExtrapolationHelp);
  return {app, [file, out, options](const Log& log) {
            const Installation installation = LoadInstallation(*file);
            RunFitLinerStage(installation, *out, log, *options);
            return 0;
          }};
}

}  // namespace simchair
