// simchair: the dynamic loads on a fixed-grip chair's rope grip as it passes
// around the bull wheel (Luger, SIMCHAIR). One executable, one subcommand per
// stage: check, ring, rubber, fit-liner, combine, simulate, run, compare, sweep.
#include <malloc.h>
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "pipeline/command.h"
#include "simchair/version.h"

namespace {

// Backs the main heap with transparent huge pages where the kernel gives them
// on request (THP "madvise", Debian's default): a fresh process faults in
// every 4 kB page it touches, ~5 us each on this machine, and `simchair ring`
// touched ~1 400 heap pages (1 800 faults with start-up) for ~10 ms of its
// ~50 ms; with 2 MB pages, 800 faults and 39 ms (perf stat, 2 x 20 runs).
// The heap is grown once by 1 MB plus a 64 MB pad and advised; RSS grows only
// by the 2 MB pages touched. Skipped when the allocator is not glibc's brk
// heap (the sanitizers bring their own).
void BackTheHeapWithHugePages() {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  constexpr std::size_t kPad = std::size_t{64} << 20;
  mallopt(M_TOP_PAD, static_cast<int>(kPad));
  void* probe = std::malloc(std::size_t{1} << 20);  // larger than the heap's free top: grows it by 1 MB + the pad
  const auto p = reinterpret_cast<std::uintptr_t>(probe);
  const auto top = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  if (probe != nullptr && p < top && top - p <= kPad + 2 * kHugePage) {
    const std::uintptr_t begin = (p + kHugePage - 1) & ~(kHugePage - 1), end = top & ~(kHugePage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
  std::free(probe);
}

// Ctrl-C (SIGINT) or a kill (SIGTERM, SIGHUP) ends the process at once with
// one line saying so: a stage's temporary directory ("rubber.tmp.PID") is
// what is left, and the next `simchair run` into the directory removes it.
// Only write(2) and _exit here (async-signal-safe).
char interrupted_message[256] = "simchair: interrupted\n";

void OnInterrupt(int signal_number) {
  const ssize_t written = ::write(STDERR_FILENO, interrupted_message, std::strlen(interrupted_message));
  (void)written;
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
  // UMFPACK allocates and frees its numeric workspace (tens of MB) at every
  // factorisation of the frictional rubber tangent; glibc serves blocks that
  // large by mmap and unmaps them on free, so every Newton iteration faulted
  // its workspace in again (a third of the rubber stage's CPU time, measured
  // with perf). Keep large blocks on the heap instead.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  BackTheHeapWithHugePages();
  CLI::App app{"simchair: dynamic loads on a chair-lift rope grip passing the bull wheel.\n"
               "SI units throughout (m, kg, s, N, Pa); angles in degrees on the command line."};
  app.set_version_flag("--version", std::string("simchair ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough();
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "print errors only");
  app.add_flag("-v,--verbose", verbose, "print solver details (residual norms, steps)");

  std::vector<Command> commands = {
      RegisterCheckCommand(app),   RegisterRingCommand(app),     RegisterRubberCommand(app),
      RegisterFitLinerCommand(app), RegisterCombineCommand(app), RegisterSimulateCommand(app),
      RegisterRunCommand(app),     RegisterCompareCommand(app), RegisterRainflowCommand(app)};
  RegisterSweepCommands(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message; a bad command line is bad input (exit 2, as
    // every other input error), --help and --version succeed (0).
    return app.exit(e) == 0 ? 0 : 2;
  }
  const Log log(quiet ? Log::Level::kQuiet : verbose ? Log::Level::kVerbose : Log::Level::kNormal);
  for (const Command& command : commands) {
    if (!command.app->parsed()) continue;
    ReportInterrupts(command.app->get_name());
    try {
      return command.run(log);
    } catch (const InputError& e) {
      std::cerr << "simchair " << command.app->get_name() << ": error: " << e.what() << "\n";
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
