// RenderSvgPlot (core/gnuplot.h): an SVG is written atomically (no temporary
// files left), a gnuplot error is a warning with gnuplot's message and no SVG,
// and without gnuplot on the PATH the plot is skipped with a warning.
#include "core/gnuplot.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>
#include <thread>

namespace simchair::gnuplot_test {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int FilesIn(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(Gnuplot, WritesTheSvgAndNothingElse) {
  const fs::path dir = FreshDir("gnuplot_ok");
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  ASSERT_TRUE(RenderSvgPlot(dir / "p.svg", "set xlabel 'x [m]'\nplot '-' using 1:2 with lines\n0 0\n1 1\ne\n", log));
  std::ifstream svg(dir / "p.svg");
  const std::string text{std::istreambuf_iterator<char>(svg), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("x [m]"), std::string::npos);
  EXPECT_EQ(FilesIn(dir), 1);
  EXPECT_EQ(out.str(), "");
}

TEST(Gnuplot, AScriptErrorIsAWarningAndLeavesNoFile) {
  const fs::path dir = FreshDir("gnuplot_error");
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  EXPECT_FALSE(RenderSvgPlot(dir / "p.svg", "plot no_such_function(x)\n", log));
  EXPECT_NE(out.str().find("gnuplot failed for"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("no_such_function"), std::string::npos) << out.str();
  EXPECT_EQ(FilesIn(dir), 0);
}

// One process, several plots, each from a reset state (an arrow of the first
// is not in the second); a failing plot is reported, those around it drawn.
TEST(Gnuplot, SeveralPlotsFromOneProcess) {
  const fs::path dir = FreshDir("gnuplot_several");
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  EXPECT_EQ(RenderSvgPlots({{dir / "a.svg", "set arrow from 0,0 to 1,1\nset title 'first'\nplot x\n"},
                            {dir / "b.svg", "set title 'second'\nplot x**2\n", "400,300"}},
                           log),
            2);
  auto text = [](const fs::path& f) {
    std::ifstream in(f);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  EXPECT_NE(text(dir / "a.svg").find("first"), std::string::npos);
  EXPECT_NE(text(dir / "b.svg").find("second"), std::string::npos);
  EXPECT_NE(text(dir / "b.svg").find("width=\"400\""), std::string::npos);
  EXPECT_EQ(FilesIn(dir), 2);
  EXPECT_EQ(out.str(), "");
  const fs::path bad = FreshDir("gnuplot_several_bad");
  EXPECT_EQ(RenderSvgPlots({{bad / "a.svg", "plot x\n"},
                            {bad / "b.svg", "plot no_such_function(x)\n"},
                            {bad / "c.svg", "plot '-' using 1:2 with lines\n0 0\n1 1\ne\n"}},
                           log),
            2);
  EXPECT_TRUE(fs::exists(bad / "a.svg"));
  EXPECT_TRUE(fs::exists(bad / "c.svg"));
  EXPECT_NE(out.str().find("gnuplot failed for " + (bad / "b.svg").string()), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("no_such_function"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("c.svg"), std::string::npos) << out.str();
  EXPECT_EQ(FilesIn(bad), 2);
}

// A directory with a quote and a space in its name (gnuplot's strings are
// quoted).
TEST(Gnuplot, PathsWithQuotesAndSpaces) {
  const fs::path dir = FreshDir("gnuplot it's here");
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  EXPECT_TRUE(RenderSvgPlot(dir / "a plot.svg", "plot x\n", log)) << out.str();
  EXPECT_TRUE(fs::exists(dir / "a plot.svg"));
  EXPECT_EQ(FilesIn(dir), 1);
}

// One session serves several batches, from two threads at once.
TEST(Gnuplot, ASessionServesBatchesFromSeveralThreads) {
  const fs::path dir = FreshDir("gnuplot_session");
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  GnuplotSession session(log);
  const auto svg = [&dir](const char* stem, int i) {  // a stream, not operator+: GCC 12 warns falsely on that chain
    std::ostringstream name;
    name << stem << i << ".svg";
    return dir / name.str();
  };
  int written[2] = {0, 0};
  std::thread a([&] {
    for (int i = 0; i < 3; ++i) written[0] += session.Render({{svg("a", i), "plot x\n"}});
  });
  std::thread b([&] {
    for (int i = 0; i < 3; ++i)
      written[1] += session.Render({{svg("b", i), "plot sin(x)\n"}, {svg("c", i), "plot cos(x)\n"}});
  });
  a.join();
  b.join();
  EXPECT_EQ(written[0], 3);
  EXPECT_EQ(written[1], 6);
  EXPECT_EQ(FilesIn(dir), 9);
  EXPECT_EQ(out.str(), "");
}

// A plot that keeps gnuplot busy beyond the timeout (here a 5 s sleep) is a
// timeout warning, not a hang: gnuplot is killed, and the session starts a
// new one for the next plot.
TEST(Gnuplot, AHungPlotTimesOutAndTheSessionRecovers) {
  const fs::path dir = FreshDir("gnuplot_hung");
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  GnuplotSession session(log, GnuplotSession::Start::kAtFirstPlot, 1.0);
  EXPECT_EQ(session.Render({{dir / "hung.svg", "system('sleep 5')\nplot x\n"}}), 0);
  EXPECT_NE(out.str().find("did not answer within the timeout while drawing " + (dir / "hung.svg").string()),
            std::string::npos)
      << out.str();
  EXPECT_EQ(session.Render({{dir / "next.svg", "plot x\n"}}), 1);
  EXPECT_EQ(FilesIn(dir), 1);
}

TEST(Gnuplot, WithoutGnuplotThePlotIsSkippedWithAWarning) {
  const fs::path dir = FreshDir("gnuplot_missing");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", dir.c_str(), 1);  // an empty directory: no gnuplot
  std::ostringstream out;
  const Log log(Log::Level::kNormal, out, false);
  const bool rendered = RenderSvgPlot(dir / "p.svg", "plot x\n", log);
  setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(rendered);
  EXPECT_NE(out.str().find("gnuplot not found"), std::string::npos) << out.str();
  EXPECT_EQ(FilesIn(dir), 0);
}

// Every plot's data goes through one writer: rows as printf's %.<digits>g,
// a value that is not finite as gnuplot's missing point.
TEST(Gnuplot, DataBlockRowsAtTheirDigits) {
  EXPECT_EQ(GnuplotDataBlock("d", std::vector<std::vector<double>>{{1.0, 0.123456789}, {-2.5e-7, 3.0}}),
            "$d << EOD\n1 0.123457\n-2.5e-07 3\nEOD\n");
  EXPECT_EQ(GnuplotDataBlock("hd", std::vector<std::vector<double>>{{1.0 / 3.0}}, 10), "$hd << EOD\n0.3333333333\nEOD\n");
  EXPECT_EQ(GnuplotDataBlock("f", std::vector<std::vector<double>>{{std::nan(""), std::numeric_limits<double>::infinity()}}),
            "$f << EOD\nNaN NaN\nEOD\n");
  Eigen::MatrixXd m(2, 2);
  m << 1.0, 2.0, 3.0, 4.0;
  EXPECT_EQ(GnuplotDataBlock("k1", m), "$k1 << EOD\n1 2\n3 4\nEOD\n");
  EXPECT_EQ(GnuplotDataBlock("e", std::vector<std::vector<double>>{}), "$e << EOD\nEOD\n");
}

}  // namespace
}  // namespace simchair::gnuplot_test
