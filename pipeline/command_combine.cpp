// `simchair combine FILE --out DIR`: the effective guide-ring characteristic
// (steel ring k1 in series with the rubber cushion, paper Fig. 10) and the
// hold-down ring's moment table, stages/combine_stage.h.
#include <memory>
#include <string>

#include "stages/combine_stage.h"
#include "core/installation.h"
#include "pipeline/command.h"

namespace simchair {

Command RegisterCombineCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand("combine", "combine steel ring and rubber cushion in series; hold-down ring moment table");
  app->footer(
      "Reads from DIR the tables of `simchair ring` (guide_ring_k1.csv) and `simchair rubber`\n"
      "(hold_down_insert.csv, guide_ring_cushion.csv) and [hold_down_ring] lever (m) with the\n"
      "derived contact angle, [guide_ring] position_deg and steel.feet. Writes into DIR:\n"
      "  guide_ring_effective.csv       depth_m (arm into the unloaded cushion), F_res_N, alpha_deg,\n"
      "                                 F_h_N (outward), F_v_N (up): force of the guide ring on the arm\n"
      "  guide_ring_effective_grid.csv  the same over the load position, position_deg 0 .. 180/feet\n"
      "  guide_ring_effective_offsets.csv  the same over the approach offset (offset_m, the cushion\n"
      "                                 FE's approach_offsets): the table simulate uses\n"
      "  hold_down_ring.csv             depth_m, force_N: the insert's curve simulate uses, and as\n"
      "                                 phi_rad, M_Nm the nominal state's moment (steel taken as rigid)\n"
      "  guide_ring_effective.svg, hold_down_ring.svg  each beside its parts (paper Figs. 13, 9)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  app->add_option("FILE", *file, kInstallationFileHelp)->required();
  app->add_option("--out", *out, "directory with the ring and rubber tables; outputs go there too")->required();
  return {app, [file, out](const Log& log) {
            const Installation installation = LoadInstallation(*file);
            RunCombineStage(installation, CombineInputs::InDirectory(*out), *out, log);
            return 0;
          }};
}

}  // namespace simchair
