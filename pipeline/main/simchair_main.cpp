// simchair: the dynamic loads on a fixed-grip chair's rope grip as it passes
// around the bull wheel (Luger, SIMCHAIR). One executable, one subcommand per
// stage: check, ring, rubber, fit-liner, combine, simulate, run, compare, sweep, sensitivity.
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "characteristics/solver_log.h"
#include "core/error.h"
#include "core/process_tuning.h"
#include "fe/sparse_solvers.h"
#include "pipeline/command.h"
#include "pipeline/run_directory.h"
#include "simchair/version.h"

namespace {

// Ctrl-C (SIGINT) or a kill (SIGTERM, SIGHUP) ends the process at once with
// one line saying so: a stage's temporary directory ("rubber.tmp.PID") is
// what is left, and the next `simchair run` into the directory removes it.
// Only write(2) and _exit here (async-signal-safe).
char interrupted_message[256] = "simchair: interrupted\n";

void OnInterrupt(int signal_number) {
  const ssize_t written = ::write(STDERR_FILENO, interrupted_message, std::strlen(interrupted_message));
  (void)written;
  simchair::AppendInterruptionToMarker(signal_number);  // a run's run-incomplete.txt says so
  ::_exit(128 + signal_number);
}

void ReportInterrupts(const std::string& command) {
  const std::string message = "\nsimchair " + command +
                              ": interrupted; no stage that was running wrote its results (the next `simchair run` "
                              "removes what it left)\n";
  std::strncpy(interrupted_message, message.c_str(), sizeof(interrupted_message) - 1);
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal_number, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace simchair;
  TuneAllocatorForLargeSolves();  // as every test and benchmark program does (core/process_tuning.h)
  CLI::App app{"simchair: dynamic loads on a chair-lift rope grip passing the bull wheel.\n"
               "SI units throughout (m, kg, s, N, Pa); angles in degrees on the command line."};
  app.set_version_flag("--version", std::string("simchair ") + kVersion + "\nBLAS: " + DenseKernelLibrary());
  app.require_subcommand(1);
  app.fallthrough();
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "print errors only");
  app.add_flag("-v,--verbose", verbose, "print solver details (residual norms, steps)");

  std::vector<Command> commands = {
      RegisterCheckCommand(app),   RegisterRingCommand(app),     RegisterRubberCommand(app),
      RegisterFitLinerCommand(app), RegisterCombineCommand(app), RegisterSimulateCommand(app),
      RegisterRunCommand(app),     RegisterCompareCommand(app), RegisterRainflowCommand(app),
      RegisterStagesCommand(app),  RegisterSensitivityCommand(app)};
  RegisterSweepCommands(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message; a bad command line is bad input (exit 2, as
    // every other input error), --help and --version succeed (0).
    return app.exit(e) == 0 ? 0 : 2;
  }
  const Log log(quiet ? Log::Level::kQuiet : verbose ? Log::Level::kVerbose : Log::Level::kNormal);
  SetSolverLogVerbose(verbose);  // Ceres' own log only with -v
  for (const Command& command : commands) {
    if (!command.app->parsed()) continue;
    ReportInterrupts(command.app->get_name());
    try {
      return command.run(log);
    } catch (const InputError& e) {
      std::cerr << "simchair " << command.app->get_name() << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::filesystem::filesystem_error& e) {
      // A path the user named (an --out that is a file, a directory without
      // write permission): bad input, said plainly.
      std::cerr << "simchair " << command.app->get_name() << ": error: " << e.path1().string() << ": "
                << e.code().message() << "\n";
      return 2;
    } catch (const SolverError& e) {
      std::cerr << "simchair " << command.app->get_name() << ": solver failed: " << e.what()
                << "\nNo output was written for the failed stage.\n";
      return 3;
    } catch (const std::exception& e) {
      std::cerr << "simchair " << command.app->get_name() << ": internal error: " << e.what() << "\n";
      return 4;
    }
  }
  return 1;
}
