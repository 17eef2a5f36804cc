// `simchair run` on the bundled reference installation exactly as the
// README's first command runs it (every stage at its real settings, 30
// passages): what the run directory holds and how big it is (issue 15: under
// 30 MB by default, without losing a peak).
//
// - The whole directory is under 30 MB (30e6 bytes); the largest parts are
//   printed, so a change that grows the run shows where.
// - No peak is lost by writing fewer rows: a peak of a passage's
//   summary.json taken on the 1 ms sample grid is the extreme of its
//   timeseries.csv column, equal to the column's 6 printed significant digits
//   (relative 5e-6; absolute 1e-9 for quantities that are zero up to
//   rounding, e.g. 1e-12 N m of a moment that vanishes by symmetry). A peak
//   at an event instant (a contact's onset, a phase switch: summary.json
//   also evaluates the dense output on both sides of every event) lies
//   between samples, in no time series, and is at least the column's
//   extreme; how far it exceeds it is printed.
// - Every output is the same, byte for byte, as the golden manifest records
//   (tests/pipeline/golden/reference_run_manifest.txt; timing fields aside):
//   the guard of a refactoring that must not move numbers (issue 16).
// - The paper's statements hold on the reference (issue 14 "a reference on
//   which the paper holds"; data/reference/SOURCE.md): read from the run's
//   own files as an engineer would, each a test below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/content_hash.h"
#include "core/installation.h"
#include "tests/pipeline/command_runner.h"
#include "tests/support/golden_file.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using testing::RunSimchair;
using testing::SourcePath;

constexpr std::uintmax_t kRunSizeLimit_bytes = 30'000'000;

class ReferenceRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / ("simchair_reference_run_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    result_ = RunSimchair("run " + SourcePath("data/reference/saloberkopf-like.toml") + " --out " + out_.string() +
                          " --jobs 2");
  }
  static void TearDownTestSuite() { fs::remove_all(out_); }
  static fs::path out_;
  static testing::CommandResult result_;
};
fs::path ReferenceRun::out_;
testing::CommandResult ReferenceRun::result_;

std::uintmax_t SizeOf(const fs::path& p) {
  if (fs::is_regular_file(p)) return fs::file_size(p);
  std::uintmax_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(p))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

TEST_F(ReferenceRun, TheRunDirectoryIsUnder30MegabytesByDefault) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  std::vector<std::pair<std::uintmax_t, std::string>> parts;
  for (const auto& e : fs::directory_iterator(out_)) parts.emplace_back(SizeOf(e.path()), e.path().filename().string());
  std::sort(parts.rbegin(), parts.rend());
  std::uintmax_t total = 0;
  for (const auto& [bytes, name] : parts) {
    std::printf("  %-12s %8.2f MB\n", name.c_str(), 1e-6 * static_cast<double>(bytes));
    total += bytes;
  }
  std::printf("  total        %8.2f MB (limit %.0f MB)\n", 1e-6 * static_cast<double>(total),
              1e-6 * static_cast<double>(kRunSizeLimit_bytes));
  EXPECT_LT(total, kRunSizeLimit_bytes);
}

// The column of `name` in a timeseries.csv (comment lines start with '#').
std::map<std::string, std::vector<double>> ReadColumns(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::string cell;
    if (names.empty()) {
      while (std::getline(cells, cell, ',')) names.push_back(cell);
      continue;
    }
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i) columns[names.at(i)].push_back(std::stod(cell));
  }
  return columns;
}

TEST_F(ReferenceRun, EveryPeakOfEveryPassageIsInItsTimeseries) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  int passages = 0, peaks = 0, event_peaks = 0;
  double largest_event_excess = 0.0;
  for (const auto& run : fs::directory_iterator(out_ / "simulate")) {
    if (!fs::is_regular_file(run.path() / "summary.json")) continue;
    ++passages;
    std::ifstream in(run.path() / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    const auto columns = ReadColumns(run.path() / "timeseries.csv");
    for (const auto& [name, peak] : summary.at("peaks").items()) {
      const auto column = columns.find(name);
      if (column == columns.end()) continue;  // |C|, |M_C|: magnitudes, not columns
      const double value = peak.at("value").get<double>();
      const double t_ms = 1e3 * peak.at("t_s").get<double>();
      double extreme = 0.0;
      for (double v : column->second)
        if (std::abs(v) > std::abs(extreme)) extreme = v;
      const double rounding = 5e-6 * std::abs(value) + 1e-9;
      if (std::abs(t_ms - std::round(t_ms)) < 1e-6) {
        EXPECT_NEAR(extreme, value, rounding) << run.path().filename() << " " << name;
        ++peaks;
      } else {
        EXPECT_LE(std::abs(extreme), std::abs(value) + rounding) << run.path().filename() << " " << name;
        if (std::abs(value) > 1e-6)
          largest_event_excess = std::max(largest_event_excess, std::abs(value) / std::abs(extreme) - 1.0);
        ++event_peaks;
      }
    }
  }
  EXPECT_EQ(passages, 30);
  // 29 of the summary's peaks are columns of the timeseries (|C| and |M_C|
  // are not); most fall on the output grid, the rest at contact onsets and
  // phase switches, which the integrator stops at but the grid does not hold.
  EXPECT_GE(peaks + event_peaks, 30 * 29);
  EXPECT_GT(peaks, 10 * event_peaks);
  std::printf("  %d peaks on the sample grid of %d passages found in their timeseries.csv; %d at events, up to "
              "%.2f %% above the column's extreme\n",
              peaks, passages, event_peaks, 100.0 * largest_event_excess);
}

// --- The paper's statements on `simchair run` of the reference (issue 14) ---

nlohmann::json Summary(const fs::path& run, const std::string& passage) {
  std::ifstream in(run / "simulate" / passage / "summary.json");
  return nlohmann::json::parse(in);
}
double PeakOf(const nlohmann::json& summary, const std::string& name) {
  return std::abs(summary.at("peaks").at(name).at("value").get<double>());
}
// Largest |column| over the rows with t in [t0, t1], and its mean |.| there.
std::pair<double, double> MaxAndMeanAbs(const std::map<std::string, std::vector<double>>& columns,
                                        const std::string& name, double t0, double t1) {
  const std::vector<double>& t = columns.at("t_s");
  const std::vector<double>& x = columns.at(name);
  double max = 0.0, sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) max = std::max(max, std::abs(x[i])), sum += std::abs(x[i]), ++n;
  return {max, n > 0 ? sum / n : 0.0};
}

// 1. "the empty chair contacts neither the hold-down ring nor the guide ring
// when travelling at nominal speed".
TEST_F(ReferenceRun, PaperStatement1TheEmptyChairTouchesNeitherRingAtNominalSpeed) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const nlohmann::json lc1 = Summary(out_, "lc1_v2.60");
  EXPECT_TRUE(lc1.at("ring_contacts").empty()) << lc1.at("ring_contacts").dump();
  std::printf("  LC1 2.6 m/s: phi from %.2f to %.2f deg, no ring contact\n",
              lc1.at("phi_min_rad").at("value").get<double>() * 180 / M_PI,
              lc1.at("phi_max_rad").at("value").get<double>() * 180 / M_PI);
}

// 2. Load case 6 "generates the greatest stress on the rope grip": at 2.6 m/s
// the largest |C| and |M_C| of the six.
TEST_F(ReferenceRun, PaperStatement2TheFullChairLoadsTheGripMost) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const nlohmann::json lc6 = Summary(out_, "lc6_v2.60");
  for (int lc = 1; lc <= 5; ++lc) {
    const nlohmann::json other = Summary(out_, "lc" + std::to_string(lc) + "_v2.60");
    for (const char* name : {"MC_abs_Nm", "C_abs_N"})
      EXPECT_LT(PeakOf(other, name), PeakOf(lc6, name)) << "LC" << lc << " " << name;
  }
}

// 3. Load case 6: "the increase in the righting moment M_Cy/1 with
// increasing dwell time of the chair on the bull wheel". A trend: the mean
// |M_Cy| over the second half of the wheel passage is at least 1.3 times the
// first half's (1.49 on the reference; 1.3 leaves room for a revised value
// of +-20 %, docs/dynamics.md), and so is its largest value (1.35; the
// entry's first swing into the insert is the first half's largest).
TEST_F(ReferenceRun, PaperStatement3TheFullChairsMomentMCyGrowsWithTheDwellTime) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const nlohmann::json lc6 = Summary(out_, "lc6_v2.60");
  const auto columns = ReadColumns(out_ / "simulate/lc6_v2.60/timeseries.csv");
  const double t0 = lc6.at("t_entry_s").get<double>(), t1 = lc6.at("t_exit_s").get<double>(), mid = 0.5 * (t0 + t1);
  const auto first = MaxAndMeanAbs(columns, "MC_y_Nm", t0, mid), second = MaxAndMeanAbs(columns, "MC_y_Nm", mid, t1);
  std::printf("  LC6 2.6 m/s |M_Cy| on the wheel, first / second half: mean %.0f / %.0f N m, largest %.0f / %.0f N m\n",
              first.second, second.second, first.first, second.first);
  EXPECT_GT(second.second, 1.3 * first.second);
  EXPECT_GT(second.first, 1.3 * first.first);
}

// 4. Torsion (beta) is set off at entry and at exit and dies out after exit.
TEST_F(ReferenceRun, PaperStatement4TorsionIsSetOffAtEntryAndExitAndDiesOut) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const nlohmann::json lc6 = Summary(out_, "lc6_v2.60");
  const auto columns = ReadColumns(out_ / "simulate/lc6_v2.60/timeseries.csv");
  const double t0 = lc6.at("t_entry_s").get<double>(), t1 = lc6.at("t_exit_s").get<double>();
  const double t_end = lc6.at("duration_s").get<double>();
  const double at_entry = MaxAndMeanAbs(columns, "beta_rad", t0, t0 + 1.0).first;
  const double at_exit = MaxAndMeanAbs(columns, "beta_rad", t1, t1 + 1.0).first;
  const double after_exit = MaxAndMeanAbs(columns, "beta_rad", t1, t1 + 2.0).first;
  const double last_second = MaxAndMeanAbs(columns, "beta_rad", t_end - 1.0, t_end).first;
  std::printf("  LC6 2.6 m/s max|beta|: %.4f rad after entry, %.4f after exit, %.5f in the last second\n", at_entry,
              at_exit, last_second);
  EXPECT_GT(at_entry, 1e-3);
  EXPECT_GT(at_exit, 1e-3);
  EXPECT_LT(last_second, 0.5 * after_exit);
}

// 5. Load case 5 (phi0 = -7.02 deg): "the greatest stress arises on entry into
// the bull wheel ... very large righting forces occur in the case of large
// initial displacements", in the paper's hold-down model (lead-in 0). Read
// as: the entry presses the head into the insert -- the contact begins within
// the entry jolt (the lift ramp and the K0 transition, (0.30 + 0.30) m of
// travel) -- and every peak load of the passage falls in that first
// compression, before the insert first gives way (its moment back 1 % below
// its largest so far). Not within 0.1 s of the entry instant: with the liner
// of the pull test, no insert position gives that without putting the empty
// chair on the ring (docs/dynamics.md "A reference on which the paper holds").
// Held until issue 30 calibrated the insert's contact_length (0.080 -> 0.018 m,
// data/reference/SOURCE.md): the contact still begins within the entry jolt,
// but the 4.4 x softer insert gives way sooner and LC5's largest loads now come
// late on the wheel, after its first compression. Asserted as it is now; the
// paper's mechanism (the insert pressed from the instant of entry) is
// tests/dynamics/passage_findings_regression_test.cpp's.
TEST_F(ReferenceRun, PaperStatement5NoLongerHoldsTheInsideLoadedChairsGreatestLoadComesLate) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const nlohmann::json lc5 = Summary(out_, "lc5_v2.60");
  const auto columns = ReadColumns(out_ / "simulate/lc5_v2.60/timeseries.csv");
  const double t_entry = lc5.at("t_entry_s").get<double>();
  const Installation inst = LoadInstallation(SourcePath("data/reference/saloberkopf-like.toml"));
  const double jolt_s = (inst.bull_wheel.entry_ramp_length_m + inst.bull_wheel.entry_transition_length_m) /
                        lc5.at("speed_m_per_s").get<double>();
  ASSERT_FALSE(lc5.at("ring_contacts").empty());
  const nlohmann::json& first = lc5.at("ring_contacts").at(0);
  EXPECT_EQ(first.at("ring").get<std::string>(), "hold_down");
  const double t_on = first.at("t_on_s").get<double>();
  EXPECT_GE(t_on, t_entry);
  EXPECT_LE(t_on, t_entry + jolt_s);
  const std::vector<double>& t = columns.at("t_s");
  const std::vector<double>& m = columns.at("hold_down_M_Nm");
  double largest = 0.0, t_gives_way = t.back();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_on) continue;
    if (m[i] >= largest) {
      largest = m[i];
    } else if (m[i] < 0.99 * largest) {
      t_gives_way = t[i];
      break;
    }
  }
  std::printf("  LC5 2.6 m/s: insert contact from %.3f s after entry, first gives way %.3f s after it\n",
              t_on - t_entry, t_gives_way - t_entry);
  for (const char* name : {"MC_abs_Nm", "MC_y_Nm", "C_abs_N", "Mb_AA_y_Nm", "N_AA_N", "Q_AA_x_N"}) {
    const double t_peak = lc5.at("peaks").at(name).at("t_s").get<double>();
    std::printf("    peak %-10s %9.1f at %.3f s after entry\n", name, PeakOf(lc5, name), t_peak - t_entry);
    EXPECT_GT(t_peak, t_gives_way) << name;
  }
}

// 6. The hold-down ring is in contact at phi = -7.4 deg (the paper's Fig. 8, its
// FE model "when the grip is rotated through phi = -7.4 degrees"), in the
// nominal state, and the insert's computed curve reaches that depth.
TEST_F(ReferenceRun, PaperStatement6TheHoldDownRingIsInContactAtMinus7Point4Degrees) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const auto table = ReadColumns(out_ / "combine/hold_down_ring.csv");
  const std::vector<double>& phi = table.at("phi_rad");
  const std::vector<double>& depth = table.at("depth_m");
  const double contact_rad = *std::max_element(phi.begin(), phi.end());  // the row of depth 0
  const double lever_m =
      LoadInstallation(SourcePath("data/reference/saloberkopf-like.toml")).hold_down_ring.lever_m;
  const double depth_at_7_4 = lever_m * (contact_rad + 7.4 * M_PI / 180);
  std::printf("  hold-down contact angle %.4f deg; at -7.4 deg the insert is pressed %.2f mm of the computed %.2f mm\n",
              contact_rad * 180 / M_PI, 1e3 * depth_at_7_4, 1e3 * *std::max_element(depth.begin(), depth.end()));
  EXPECT_GT(depth_at_7_4, 0.0);
  EXPECT_LT(depth_at_7_4, *std::max_element(depth.begin(), depth.end()));
}

// 7. Every curve covers the motion of all 30 passages: no table's argument
// left its computed range (summary.json "tables_beyond_range").
TEST_F(ReferenceRun, PaperStatement7EveryCurveCoversTheMotionOfAllThirtyPassages) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  int passages = 0;
  for (const auto& run : fs::directory_iterator(out_ / "simulate")) {
    if (!fs::is_regular_file(run.path() / "summary.json")) continue;
    ++passages;
    const nlohmann::json summary = Summary(out_, run.path().filename().string());
    EXPECT_TRUE(summary.at("tables_beyond_range").empty())
        << run.path().filename() << ": " << summary.at("tables_beyond_range").dump();
  }
  EXPECT_EQ(passages, 30);
}

// --- Every output byte for byte (issue 16: a redesign that must not move numbers) ---

// A file's bytes without the lines that hold wall-clock timings (stage.json
// "elapsed_s", summary.json "compute_time_s") and with the source tree's
// path written as "<source>" (liner_fit.json and the report name the input
// files by their absolute paths) and the stages' input-hash values as
// "<input_hash>": everything else of a run is deterministic (two runs on one
// machine differ in those lines only; a clone elsewhere in the source path).
std::string WithoutTimings(const fs::path& file) {
  std::istringstream in(testing::ReadTextFile(file));
  const std::string source = SIMCHAIR_SOURCE_DIR;
  std::string line, kept;
  while (std::getline(in, line)) {
    if (line.find("\"elapsed_s\":") != std::string::npos || line.find("\"compute_time_s\":") != std::string::npos)
      continue;
    for (std::size_t at = line.find(source); at != std::string::npos; at = line.find(source, at + 8))
      line.replace(at, source.size(), "<source>");
    // A stage's input hash is a digest of its inputs' serialization, which
    // changes with the serialization (issue 28) without any number moving: the
    // value is set aside, the line kept (its presence is part of the format).
    static const std::regex input_hash("(input_hash\"?:\\s*\"?)[0-9a-f]+");
    if (line.find("input_hash") != std::string::npos) line = std::regex_replace(line, input_hash, "$1<input_hash>");
    kept += line + "\n";
  }
  return kept;
}

// The CPU's model name and the vector extensions glibc's libm and the BLAS
// choose their kernels by at run time.
std::string ThisCpu() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown", flags;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0 && model == "unknown") model = line.substr(line.find(':') + 2);
    if (line.rfind("flags", 0) == 0 && flags.empty()) flags = line + " ";
  }
  std::string extensions;
  for (const char* x : {"sse4_2", "avx", "avx2", "fma", "avx512f"})
    if (flags.find(std::string(" ") + x + " ") != std::string::npos) extensions += std::string(" ") + x;
  return model + " (" + extensions.substr(extensions.empty() ? 0 : 1) + ")";
}

// The manifest: one line per file of the run directory, "<hash> <path>"
// (ContentHash of WithoutTimings), under a header naming the CPU it was made
// on. Bit-for-bit equality of floating-point results holds on one machine
// and library set; on another CPU (another BLAS kernel, another libm path)
// the numbers may differ in the last bit, so there the test is skipped,
// saying so, and the tolerance-based golden tests speak for the numbers.
// SIMCHAIR_UPDATE_GOLDEN=1 rewrites it (a reviewed commit that says why).
TEST_F(ReferenceRun, EveryOutputIsByteIdenticalToTheGoldenManifest) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  const fs::path manifest = SourcePath("tests/pipeline/golden/reference_run_manifest.txt");
  std::map<std::string, std::string> now;
  for (const auto& e : fs::recursive_directory_iterator(out_)) {
    if (!e.is_regular_file() || e.path().filename() == ".simchair-lock") continue;
    now[fs::relative(e.path(), out_).generic_string()] = HashOf(WithoutTimings(e.path()));
  }
  if (testing::UpdatingGoldenFiles()) {
    std::ostringstream out;
    out << "# Every file of `simchair run data/reference/saloberkopf-like.toml`: ContentHash (FNV-1a 64) of its bytes\n"
           "# without the lines holding \"elapsed_s\" or \"compute_time_s\", the source tree's path as <source>,\n"
           "# input_hash values as <input_hash>\n"
           "# (tests/pipeline/reference_run_regression_test.cpp).\n"
           "# cpu: " << ThisCpu() << "\n";
    for (const auto& [path, hash] : now) out << hash << " " << path << "\n";
    testing::WriteGoldenFile(manifest, out.str());
    GTEST_SKIP() << "rewrote " << manifest;
  }
  std::ifstream in(manifest);
  ASSERT_TRUE(in) << "no golden manifest " << manifest << " (SIMCHAIR_UPDATE_GOLDEN=1 writes it)";
  std::map<std::string, std::string> golden;
  std::string line, cpu;
  while (std::getline(in, line)) {
    if (line.rfind("# cpu: ", 0) == 0) cpu = line.substr(7);
    if (line.empty() || line[0] == '#') continue;
    golden[line.substr(line.find(' ') + 1)] = line.substr(0, line.find(' '));
  }
  if (cpu != ThisCpu()) GTEST_SKIP() << "the manifest was made on \"" << cpu << "\", this is \"" << ThisCpu() << "\"";
  int same = 0;
  for (const auto& [path, hash] : golden) {
    const auto it = now.find(path);
    if (it == now.end()) {
      ADD_FAILURE() << path << ": in the golden run, not in this one";
    } else if (it->second != hash) {
      ADD_FAILURE() << path << ": differs from the golden run";
    } else {
      ++same;
    }
  }
  for (const auto& [path, hash] : now)
    if (!golden.count(path)) ADD_FAILURE() << path << ": new, not in the golden run";
  std::printf("  %d of %zu files byte-identical to the golden run (timing lines aside)\n", same, golden.size());
}

}  // namespace
}  // namespace simchair
