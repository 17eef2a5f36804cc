// `simchair ring FILE --out DIR`: the guide ring's steel stiffness k1 from the
// 3-D beam model (paper Figs. 10-12), stages/ring_stage.h.
#include <memory>
#include <string>

#include "core/installation.h"
#include "stages/ring_stage.h"
#include "pipeline/command.h"

namespace simchair {

Command RegisterRingCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "ring", "compute the guide ring's steel stiffness k1 (3-D beam model, paper Figs. 10-12)");
  app->footer(
      "Reads [guide_ring.steel] (radius m, feet, foot_length m, ring_section and foot_section as\n"
      "\"CHS DxT\" or \"RHS HxBxT\" in mm, youngs_modulus and shear_modulus Pa, load_points,\n"
      "elements_per_segment, elements_per_foot, foot_support = \"clamped\" | \"pinned\").\n"
      "Writes into DIR:\n"
      "  guide_ring_k1.csv  theta_deg (0 = a foot .. 180/feet = mid-segment) and the stiffness\n"
      "                     k_rr_N_per_m, k_rz_N_per_m, k_zr_N_per_m, k_zz_N_per_m (N/m; r radial\n"
      "                     outward from the wheel axis, z vertical up), then the 3x3 k3_.._N_per_m\n"
      "                     with t tangential (towards increasing theta)\n"
      "  ring_theta0.vtu    deformed ring under a 1 N outward radial load at a foot (displacement_m,\n"
      "                     rotation_rad; ParaView: Warp By Vector)\n"
      "  ring_mid.vtu       the same at mid-segment\n"
      "  guide_ring_k1.svg  with --plot: the matrix elements over theta (paper Fig. 12); `simchair run`\n"
      "                     always draws it into its report");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto plot = std::make_shared<bool>(false);
  app->add_option("FILE", *file, kInstallationFileHelp)->required();
  app->add_option("--out", *out, "output directory (created if needed)")->required();
  // The picture is on request: gnuplot's own start (~30 ms, ~80 shared
  // libraries) is as long as the whole ring computation and would double
  // the run that the issue times against CalculiX (docs/performance-ring.md).
  app->add_flag("--plot,!--no-plot", *plot,
                "draw guide_ring_k1.svg too (gnuplot, ~25 ms more); the default is --no-plot");
  return {app, [file, out, plot](const Log& log) {
            const Installation installation = LoadInstallation(*file);
            RunRingStage(installation, *out, log, RingStageOptions{.plot = *plot});
            return 0;
          }};
}

}  // namespace simchair
