#include "pipeline/run_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <vector>

#include "core/error.h"
#include "stages/all_stages.h"

namespace simchair {

namespace fs = std::filesystem;

std::string Now() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  return text;
}

RunDirectoryLock::RunDirectoryLock(const fs::path& dir, const Log& log) {
  const fs::path file = dir / ".simchair-lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(file.string() + ": cannot create the run directory's lock file");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream in(file);
    std::string holder;
    std::getline(in, holder);
    log.Warning(dir.string() + " is in use by another run (" + (holder.empty() ? "unknown process" : holder) +
                "); waiting for it to finish");
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) throw InputError(file.string() + ": cannot lock the run directory");
    }
    log.Info("the other run has finished; going on");
  }
  char host[256] = "?";
  ::gethostname(host, sizeof(host) - 1);
  const std::string holder = "simchair run, pid " + std::to_string(static_cast<long>(::getpid())) + " on " + host +
                             ", since " + Now() + "\n";
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, holder.data(), holder.size(), 0) < 0) {
    // The holder's description is for people only.
  }
}

RunDirectoryLock::~RunDirectoryLock() { ::close(fd_); }

namespace {
char marker_for_interruptions[4096] = "";
}  // namespace

void SetMarkerForInterruptions(const fs::path& marker) {
  const std::string path = marker.string();
  if (path.size() >= sizeof(marker_for_interruptions)) return;  // a note is only lost
  std::memcpy(marker_for_interruptions, path.c_str(), path.size() + 1);
}

void AppendInterruptionToMarker(int signal_number) {
  if (marker_for_interruptions[0] == '\0') return;
  const int fd = ::open(marker_for_interruptions, O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return;
  char number[3] = {static_cast<char>('0' + signal_number / 10 % 10), static_cast<char>('0' + signal_number % 10), 0};
  const char* digits = signal_number < 10 ? number + 1 : number;
  const char* parts[] = {"interrupted by signal ", digits,
                         " (Ctrl-C, kill or hangup); the stage that was running wrote nothing\n"};
  for (const char* part : parts) {
    const ssize_t written = ::write(fd, part, std::strlen(part));
    (void)written;
  }
  ::close(fd);
}

void RemoveLeftovers(const fs::path& out, const Log& log) {
  for (const fs::path& dir : {out, StageFolder(SimulateStage(), out)}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> leftovers;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec))
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) leftovers.push_back(entry.path());
    for (const fs::path& leftover : leftovers) {
      fs::remove_all(leftover, ec);
      log.Info("removed " + leftover.string() + ", left by an interrupted run");
    }
  }
}

void CheckRunFinished(const fs::path& dir) {
  const fs::path marker = dir / kRunIncompleteFile;
  if (fs::exists(marker)) {
    std::ifstream in(marker);
    std::string first, line, last;
    std::getline(in, first);
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    throw InputError(dir.string() + ": its last run did not finish (" + marker.string() + ": " + first +
                     (last.empty() ? "" : "; " + last) + "); rerun `simchair run` into it first");
  }
  if (!fs::exists(dir / "summary.csv"))
    throw InputError(dir.string() + ": no summary.csv; expected the directory of a finished `simchair run`");
}

}  // namespace simchair
