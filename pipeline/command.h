// A subcommand of the `simchair` executable: its CLI11 registration and what
// runs when the user chose it. Each command lives in its own command_*.cpp so
// that stages can be wired independently.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "core/log.h"

namespace simchair {

struct Command {
  CLI::App* app = nullptr;                 // the subcommand
  std::function<int(const Log&)> run;      // exit status
};

Command RegisterCheckCommand(CLI::App& parent);
Command RegisterRingCommand(CLI::App& parent);
Command RegisterRubberCommand(CLI::App& parent);
Command RegisterFitLinerCommand(CLI::App& parent);
Command RegisterCombineCommand(CLI::App& parent);
Command RegisterSimulateCommand(CLI::App& parent);
Command RegisterRunCommand(CLI::App& parent);
Command RegisterCompareCommand(CLI::App& parent);
Command RegisterRainflowCommand(CLI::App& parent);
Command RegisterStagesCommand(CLI::App& parent);
Command RegisterSensitivityCommand(CLI::App& parent);
void RegisterSweepCommands(CLI::App& parent, std::vector<Command>& commands);

// Shared help text for the installation-file positional argument.
inline constexpr const char* kInstallationFileHelp =
    "installation file (TOML, SI units; schema: docs/installation-schema.md)";

// --jobs: 0 (all cores) or 1 .. 1024 threads, with a message of ours (CLI11's
// NonNegativeNumber named a 309-digit upper bound; `sweep --jobs -3` was
// accepted).
inline CLI::Validator ThreadCount() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t used = 0;
        long value = -1;
        try {
          value = std::stol(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == text.size() && value >= 0 && value <= 1024) return "";
        return "got '" + text + "', expected 0 (all cores) or a thread count 1 .. 1024";
      },
      "THREADS 0..1024");
}

inline constexpr const char* kAllowTensionExtrapolationHelp =
    "fit the liner although rope.tension lies more than 25 % outside the pull test's tensions (the table and the "
    "report say that the fit is extrapolated)";

}  // namespace simchair
