// Pictures: SVGs drawn by gnuplot (Debian package gnuplot-nox) from scripts
// with inline data. Every SVG is written atomically. If gnuplot is not
// installed the plot is skipped with a warning; numbers never depend on it.
//
// A gnuplot start costs ~50 ms (it loads about a hundred shared libraries),
// drawing a plot a few: a GnuplotSession keeps one process for many plots,
// and starts it on construction so that its start-up overlaps the caller's
// computation. RenderSvgPlot(s) use a session of their own.
#pragma once

#include <sys/types.h>

#include <Eigen/Core>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "core/log.h"

namespace simchair {

struct SvgPlot {
  std::filesystem::path svg_file;
  std::string script;            // gnuplot commands without "set terminal"/"set output"; starts from `reset`
  std::string size = "800,500";  // width,height in pixels
};

// One gnuplot process reading commands from a pipe. Render() may be called
// from several threads (one batch at a time). A plot whose commands fail is
// a warning with gnuplot's message and leaves no file; the plots after it
// are drawn. If gnuplot dies or hangs (no answer for `timeout_s`), the
// remaining plots fail and the next Render() starts a new process.
class GnuplotSession {
 public:
  enum class Start { kNow, kAtFirstPlot };  // kAtFirstPlot: no process if nothing is drawn
  explicit GnuplotSession(const Log& log, Start start = Start::kNow, double timeout_s = 60.0);
  ~GnuplotSession();
  GnuplotSession(const GnuplotSession&) = delete;
  GnuplotSession& operator=(const GnuplotSession&) = delete;

  // Draws the plots and returns when they are written (or failed): how many
  // SVGs were written.
  int Render(const std::vector<SvgPlot>& plots);

 private:
  void StartProcess();  // sets pid_ or not_installed_
  void Stop();

  const Log& log_;
  const double timeout_s_;
  std::mutex mutex_;
  pid_t pid_ = -1;
  int commands_fd_ = -1;  // gnuplot's stdin: a socket, so that a write after gnuplot died fails instead of raising SIGPIPE
  int messages_fd_ = -1;  // gnuplot's stderr: error messages and the end-of-plot markers
  bool not_installed_ = false;
  long next_plot_ = 0;
};

// One plot / several plots from a session of their own. RenderSvgPlot
// returns false when the plot was not written; RenderSvgPlots how many were.
bool RenderSvgPlot(const std::filesystem::path& svg_file, const std::string& script, const Log& log,
                   const std::string& size = "800,500");
int RenderSvgPlots(const std::vector<SvgPlot>& plots, const Log& log);

// The inline data block of a script, "$name << EOD", one line per row with
// its values separated by a space, then "EOD": each value as printf's
// "%.<digits>g" (enough for the picture, not the table: the tables keep
// their own precision), a value that is not finite as NaN (gnuplot's missing
// point). Every plot's data goes through here.
std::string GnuplotDataBlock(std::string_view name, const std::vector<std::vector<double>>& rows, int digits = 6);
std::string GnuplotDataBlock(std::string_view name, const Eigen::MatrixXd& rows, int digits = 6);

}  // namespace simchair
