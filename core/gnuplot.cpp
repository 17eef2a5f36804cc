#include "core/gnuplot.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <sstream>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/atomic_file.h"

namespace simchair {
namespace {

constexpr const char* kMarker = "simchair: plot ";  // "simchair: plot <n> status <GPVAL_ERRNO>"

struct PlotOutcome {
  bool finished = false;
  int status = -1;       // gnuplot's GPVAL_ERRNO after the plot: 0 = no error
  std::string messages;  // what gnuplot wrote to stderr while drawing it
};

// A path as a gnuplot single-quoted string (a quote inside is doubled).
std::string Quoted(const std::filesystem::path& path) {
  std::string quoted = "'";
  for (const char c : path.string()) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

// Parses "simchair: plot <n> status <s>"; false for any other line.
bool ParseMarker(const std::string& line, long* plot, int* status) {
  if (line.rfind(kMarker, 0) != 0) return false;
  return std::sscanf(line.c_str() + std::char_traits<char>::length(kMarker), "%ld status %d", plot, status) == 2;
}

}  // namespace

GnuplotSession::GnuplotSession(const Log& log, Start start, double timeout_s) : log_(log), timeout_s_(timeout_s) {
  if (start == Start::kNow) {
    const std::lock_guard<std::mutex> lock(mutex_);
    StartProcess();
  }
}

GnuplotSession::~GnuplotSession() {
  const std::lock_guard<std::mutex> lock(mutex_);
  Stop();
}

void GnuplotSession::StartProcess() {
  int commands[2] = {-1, -1}, messages[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, commands) != 0) return;
  if (::pipe2(messages, O_CLOEXEC) != 0) {
    ::close(commands[0]);
    ::close(commands[1]);
    return;
  }
  // No shell: gnuplot itself, stdin from our socket, stderr into our pipe.
  // The originals are close-on-exec, so the child keeps only its 0, 1, 2.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, commands[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, messages[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string program = "gnuplot";
  char* argv[] = {const_cast<char*>(program.c_str()), nullptr};
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(commands[1]);
  ::close(messages[1]);
  if (spawned != 0) {
    ::close(commands[0]);
    ::close(messages[0]);
    not_installed_ = spawned == ENOENT;
    if (!not_installed_) log_.Warning(std::string("gnuplot could not be started: ") + std::strerror(spawned));
    return;
  }
  pid_ = pid;
  commands_fd_ = commands[0];
  messages_fd_ = messages[0];
}

void GnuplotSession::Stop() {
  if (pid_ < 0) return;
  ::close(commands_fd_);  // end of input: gnuplot exits
  ::close(messages_fd_);
  commands_fd_ = messages_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

namespace {

using SteadyClock = std::chrono::steady_clock;

// The files of one batch: each plot's script, and the SVG gnuplot draws into
// before it is renamed into place (so that a failed plot leaves no file).
struct BatchFiles {
  std::vector<std::filesystem::path> temporaries, scripts;
};

// Writes each plot's script and returns the commands that load them; plot i
// gets the number (*next_plot)++, which its marker reports back.
std::string WriteBatchScripts(const std::vector<SvgPlot>& plots, long* next_plot, BatchFiles* files) {
  const std::string suffix = ".tmp." + std::to_string(static_cast<long>(::getpid()));
  std::string commands;
  for (const SvgPlot& p : plots) {
    files->temporaries.push_back(p.svg_file.string() + suffix);
    files->scripts.push_back(p.svg_file.string() + ".gp" + suffix);
    const long n = (*next_plot)++;
    // The plot's commands go through a file: gnuplot reads a pipe one byte
    // per read(), a file buffered (a passage plot has ~200 kB of inline
    // data). Every plot from gnuplot's defaults; an error ends the `load`,
    // GPVAL_ERRNO says so, `reset errors` clears it for the next plot.
    WriteFileAtomically(files->scripts.back(), "reset\nset terminal svg size " + p.size +
                                                   " dynamic enhanced font 'Helvetica,12' background rgb 'white'\n"
                                                   "set output " + Quoted(files->temporaries.back()) + "\n" +
                                                   p.script + "\n");
    commands += "load " + Quoted(files->scripts.back()) + "\nunset output\nprint sprintf('" + kMarker +
                std::to_string(n) + " status %d', GPVAL_ERRNO)\nreset errors\n";
  }
  return commands;
}

// gnuplot's stderr during one batch, cut into lines as it arrives: a marker
// ends its plot, any other line is a message of the plot being drawn.
struct MessageLines {
  long first = 0;            // the plot number of outcomes[0]
  std::string partial_line;  // the text after the last '\n'
  std::size_t current = 0;   // the plot being drawn: stderr text belongs to it
};

void TakeMessages(const char* text, std::size_t size, MessageLines* lines, std::vector<PlotOutcome>* outcomes) {
  std::string& partial_line = lines->partial_line;
  partial_line.append(text, size);
  std::size_t begin = 0, end = 0;
  while ((end = partial_line.find('\n', begin)) != std::string::npos) {
    const std::string line = partial_line.substr(begin, end - begin);
    begin = end + 1;
    long plot = -1;
    int status = -1;
    if (ParseMarker(line, &plot, &status) && plot >= lines->first &&
        plot - lines->first < static_cast<long>(outcomes->size())) {
      lines->current = static_cast<std::size_t>(plot - lines->first);
      (*outcomes)[lines->current].finished = true;
      (*outcomes)[lines->current].status = status;
      ++lines->current;
    } else if (lines->current < outcomes->size() && !line.empty()) {
      (*outcomes)[lines->current].messages += line + "\n";
    }
  }
  partial_line.erase(0, begin);
}

// Sends as much of the commands as the socket takes now; false when gnuplot
// closed its input (it has exited).
bool SendCommands(int commands_fd, const std::string& commands, std::size_t* written_bytes,
                  SteadyClock::time_point* last_progress) {
  const ssize_t n = ::send(commands_fd, commands.data() + *written_bytes, commands.size() - *written_bytes,
                           MSG_NOSIGNAL | MSG_DONTWAIT);
  if (n > 0) {
    *written_bytes += static_cast<std::size_t>(n);
    *last_progress = SteadyClock::now();
  } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
    return false;
  }
  return true;
}

// Reads what gnuplot wrote to stderr; false at its end (gnuplot has exited).
bool ReadMessages(int messages_fd, MessageLines* lines, std::vector<PlotOutcome>* outcomes,
                  SteadyClock::time_point* last_progress) {
  char buffer[4096];
  const ssize_t n = ::read(messages_fd, buffer, sizeof buffer);
  if (n <= 0) return !(n == 0 || (errno != EINTR && errno != EAGAIN));
  *last_progress = SteadyClock::now();
  TakeMessages(buffer, static_cast<std::size_t>(n), lines, outcomes);
  return true;
}

struct ExchangeEnd {
  bool dead = false;       // gnuplot exited, hung or cannot be polled: Stop() it
  bool timed_out = false;  // no progress for the timeout: SIGKILL first
};

// Writes the commands and reads gnuplot's stderr at the same time (a plot
// with many warnings could otherwise fill the pipe while we still write),
// until the last plot's marker arrives or gnuplot is dead.
ExchangeEnd ExchangeWithGnuplot(int commands_fd, int messages_fd, const std::string& commands, double timeout_s,
                                long first, std::vector<PlotOutcome>* outcomes) {
  std::size_t written_bytes = 0;
  MessageLines lines;
  lines.first = first;
  ExchangeEnd end;
  auto last_progress = SteadyClock::now();
  while (!outcomes->back().finished && !end.dead) {
    pollfd fds[2] = {{messages_fd, POLLIN, 0}, {commands_fd, POLLOUT, 0}};
    const nfds_t count = written_bytes < commands.size() ? 2 : 1;
    const int ready = ::poll(fds, count, 1000);
    if (ready < 0 && errno != EINTR) {
      end.dead = true;  // not a timeout: gnuplot is not killed
      break;
    }
    if (ready > 0 && count == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP)) &&
        !SendCommands(commands_fd, commands, &written_bytes, &last_progress)) {
      end.dead = true;
    }
    if (ready > 0 && (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) &&
        !ReadMessages(messages_fd, &lines, outcomes, &last_progress)) {
      end.dead = true;
    }
    if (std::chrono::duration<double>(SteadyClock::now() - last_progress).count() > timeout_s) {
      end.timed_out = end.dead = true;
    }
  }
  return end;
}

// Renames each drawn SVG into place, says why each other one is missing and
// removes the batch's files: how many SVGs were written.
int PlaceSvgs(const std::vector<SvgPlot>& plots, const std::vector<PlotOutcome>& outcomes, const BatchFiles& files,
              bool timed_out, const Log& log) {
  int svgs = 0;
  std::error_code ec;
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const PlotOutcome& outcome = outcomes[i];
    const std::filesystem::path& svg = plots[i].svg_file;
    if (outcome.finished && outcome.status == 0 && std::filesystem::exists(files.temporaries[i])) {
      std::filesystem::rename(files.temporaries[i], svg, ec);
      if (!ec) {
        ++svgs;
        continue;
      }
      log.Warning("could not write " + svg.string() + ": " + ec.message());
    } else if (outcome.finished) {
      log.Warning("gnuplot failed for " + svg.string() + ": " + outcome.messages);
    } else {
      log.Warning("gnuplot " + std::string(timed_out ? "did not answer within the timeout" : "exited") +
                  " while drawing " + svg.string() + (outcome.messages.empty() ? "" : ": " + outcome.messages));
    }
    std::filesystem::remove(files.temporaries[i], ec);
  }
  for (const std::filesystem::path& script : files.scripts) std::filesystem::remove(script, ec);
  return svgs;
}

}  // namespace

int GnuplotSession::Render(const std::vector<SvgPlot>& plots) {
  if (plots.empty()) return 0;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (pid_ < 0 && !not_installed_) StartProcess();
  if (pid_ < 0) {
    for (const SvgPlot& p : plots) {
      log_.Warning((not_installed_ ? "gnuplot not found (Debian package gnuplot-nox); plot "
                                   : "gnuplot is not running; plot ") +
                   p.svg_file.string() + " skipped");
    }
    return 0;
  }
  // Plot numbers run on over the session's batches, so that a marker is
  // never mistaken for one of another batch; outcomes[n - first].
  const long first = next_plot_;
  std::vector<PlotOutcome> outcomes(plots.size());
  BatchFiles files;
  const std::string commands = WriteBatchScripts(plots, &next_plot_, &files);
  const ExchangeEnd end = ExchangeWithGnuplot(commands_fd_, messages_fd_, commands, timeout_s_, first, &outcomes);
  if (end.dead) {
    if (end.timed_out) ::kill(pid_, SIGKILL);
    Stop();  // the next Render() starts a new gnuplot
  }
  return PlaceSvgs(plots, outcomes, files, end.timed_out, log_);
}

bool RenderSvgPlot(const std::filesystem::path& svg_file, const std::string& script, const Log& log,
                   const std::string& size) {
  return RenderSvgPlots({SvgPlot{svg_file, script, size}}, log) == 1;
}

int RenderSvgPlots(const std::vector<SvgPlot>& plots, const Log& log) {
  if (plots.empty()) return 0;
  GnuplotSession session(log);
  return session.Render(plots);
}

namespace {

template <typename Columns, typename Value>
std::string DataBlock(std::string_view name, Eigen::Index rows, const Columns& columns, int digits, const Value& value) {
  std::ostringstream out;
  out.precision(digits);
  out << '$' << name << " << EOD\n";
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < columns(r); ++c) {
      if (c > 0) out << ' ';
      const double v = value(r, c);
      if (std::isfinite(v)) out << v; else out << "NaN";
    }
    out << '\n';
  }
  out << "EOD\n";
  return out.str();
}

}  // namespace

std::string GnuplotDataBlock(std::string_view name, const std::vector<std::vector<double>>& rows, int digits) {
  return DataBlock(
      name, static_cast<Eigen::Index>(rows.size()),
      [&](Eigen::Index r) { return static_cast<Eigen::Index>(rows[static_cast<std::size_t>(r)].size()); }, digits,
      [&](Eigen::Index r, Eigen::Index c) { return rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]; });
}

std::string GnuplotDataBlock(std::string_view name, const Eigen::MatrixXd& rows, int digits) {
  return DataBlock(
      name, rows.rows(), [&](Eigen::Index) { return rows.cols(); }, digits,
      [&](Eigen::Index r, Eigen::Index c) { return rows(r, c); });
}

}  // namespace simchair
