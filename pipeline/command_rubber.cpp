// `simchair rubber FILE --out DIR`: the rubber contact curves of the hold-down
// ring insert and the guide-ring cushion (stages/rubber_stage.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/installation.h"
#include "stages/rubber_stage.h"
#include "pipeline/command.h"

namespace simchair {

Command RegisterRubberCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "rubber", "compute the rubber contact curves of the hold-down insert and guide-ring cushion (2-D FE)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  app->add_option("FILE", *file, kInstallationFileHelp)->required();
  app->add_option("--out", *out,
                  "output directory: hold_down_insert.csv (depth_m, force_N, contact_width_m), "
                  "guide_ring_cushion.csv (offset_m, depth_m, F_h_N, F_v_N, F_res_N, alpha_deg), .vtu/.pvd, .svg")
      ->required();
  app->add_option("--jobs", *jobs, "threads for the insert and the cushion offsets (default: all cores)")
      ->check(ThreadCount());
  return {app, [file, out, jobs](const Log& log) {
            const Installation inst = LoadInstallation(*file);
            RunRubberStage(inst, *out, log, *jobs);
            log.Info("rubber: wrote " + (std::filesystem::path(*out) / "hold_down_insert.csv").string() + " and " +
                     (std::filesystem::path(*out) / "guide_ring_cushion.csv").string());
            return 0;
          }};
}

}  // namespace simchair
