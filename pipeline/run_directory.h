// The run directory's own files, apart from the stages' (pipeline/end_to_end_run.h):
// the lock two runs into one directory share (DIR/.simchair-lock), the
// marker of a run under way or failed (DIR/run-incomplete.txt), and the
// leftovers of a killed run (DIR/<stage>.tmp.PID.N/).
#pragma once

#include <filesystem>
#include <string>

#include "core/log.h"

namespace simchair {

inline constexpr const char* kRunIncompleteFile = "run-incomplete.txt";

// InputError unless `dir` holds a finished run: a summary.csv and no marker.
void CheckRunFinished(const std::filesystem::path& dir);

// The local time, "2026-12-24 17:55:00 UTC", for the marker and the lock.
std::string Now();

// An exclusive flock on DIR/.simchair-lock for the whole run: a second run
// into the same directory says who holds it and waits for it to end (the
// kernel drops the lock of a killed run).
class RunDirectoryLock {
 public:
  RunDirectoryLock(const std::filesystem::path& dir, const Log& log);
  ~RunDirectoryLock();
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

// The marker a signal should note "interrupted" in (empty: none): a run sets
// it while it is under way. AppendInterruptionToMarker is for the
// executable's signal handler: async-signal-safe (open, write, close on a
// path kept in a fixed buffer: the one piece of process state here, as a
// handler cannot be handed arguments).
void SetMarkerForInterruptions(const std::filesystem::path& marker);
void AppendInterruptionToMarker(int signal_number);

// Removes the temporary stage directories ("rubber.tmp.PID.N") of a run that
// was killed or interrupted: nothing else writes there while we hold the lock.
void RemoveLeftovers(const std::filesystem::path& out, const Log& log);

}  // namespace simchair
