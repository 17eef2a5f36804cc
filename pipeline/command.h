// A subcommand of the `simchair` executable: its CLI11 registration and what
// runs when the user chose it. Each command lives in its own command_*.cpp so
// that stages can be wired independently.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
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

}  // namespace simchair
