// `simchair rubber FILE --out DIR`: the rubber contact curves of the hold-down
// ring insert and the guide-ring cushion (stages/rubber_stage.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/installation.h"
#include "stages/rubber_stage.h"
#include "stages/table_contract.h"
#include "pipeline/command.h"

namespace simchair {

Command RegisterRubberCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      RubberStage().name, "compute the rubber contact curves of the hold-down insert and guide-ring cushion (2-D FE)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  app->add_option("FILE", *file, kInstallationFileHelp)->required();
  app->add_option("--out", *out,
                  "output directory: " + HoldDownInsertContract().Described() + ", " +
                      GuideRingCushionContract().Described() + ", .vtu/.pvd, .svg")
      ->required();
  app->add_option("--jobs", *jobs, "threads for the insert and the cushion offsets (default: all cores)")
      ->check(ThreadCount());
  return {app, [file, out, jobs](const Log& log) {
            const Installation inst = LoadInstallation(*file);
            RunRubberStage(inst, *out, log, *jobs);
            log.Info(RubberStage().name + ": wrote " +
                     (std::filesystem::path(*out) / HoldDownInsertContract().file).string() + " and " +
                     (std::filesystem::path(*out) / GuideRingCushionContract().file).string());
            return 0;
          }};
}

}  // namespace simchair
