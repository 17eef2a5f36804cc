// The `simchair ring` stage and command: the k1 table's format, units and
// values, the deformed-ring VTU files, the input hash, and the CLI.
#include "stages/ring_stage.h"

#include <gtest/gtest.h>

#include "tests/meshes/reference_guide_ring_steel.h"
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace simchair::guide_ring_stage_test {
namespace {

namespace fs = std::filesystem;

Installation ReferenceInstallation() {
  Installation inst;
  inst.guide_ring.steel = testing::ReferenceGuideRingSteel();
  inst.canonical_sections["guide_ring.steel"] = "radius=2.2;feet=12";
  return inst;
}

fs::path FreshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("simchair_ring_stage_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RingStage, WritesTheK1TableAndPictures) {
  const Installation inst = ReferenceInstallation();
  const fs::path dir = FreshDirectory("table");
  RunRingStage(inst, dir, Log(Log::Level::kQuiet));
  TableReadOptions options;
  options.required_columns = {"theta_deg", "k_rr_N_per_m", "k_rz_N_per_m", "k_zr_N_per_m", "k_zz_N_per_m",
                              "k3_rr_N_per_m", "k3_rt_N_per_m", "k3_tt_N_per_m"};
  const SpringTable table = ReadSpringTable(dir / "guide_ring_k1.csv", options);
  ASSERT_EQ(table.values.rows(), 31);
  EXPECT_EQ(table.columns[0], "theta_deg");
  EXPECT_EQ(table.columns[4], "k_zz_N_per_m");
  EXPECT_EQ(table.metadata.producer, "simchair ring");
  EXPECT_EQ(table.metadata.input_hash, RingStageInputHash(inst));
  EXPECT_NEAR(table.values(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(table.values(30, 0), 15.0, 1e-12);
  EXPECT_TRUE(table.values.allFinite());
  // The numbers are the model's (round trip through 17 digits).
  const GuideRingStiffness k = ComputeGuideRingStiffness(inst.guide_ring.steel);
  for (Eigen::Index i = 0; i < 31; ++i) {
    const auto& p = k.points[static_cast<size_t>(i)];
    EXPECT_DOUBLE_EQ(table.Column("k_rr_N_per_m")(i), p.k1_N_per_m(0, 0));
    EXPECT_DOUBLE_EQ(table.Column("k_rz_N_per_m")(i), p.k1_N_per_m(0, 1));
    EXPECT_DOUBLE_EQ(table.Column("k_zz_N_per_m")(i), p.k1_N_per_m(1, 1));
    EXPECT_DOUBLE_EQ(table.Column("k3_tt_N_per_m")(i), p.k1_rzt_N_per_m(2, 2));
  }
  for (const char* vtu : {"ring_theta0.vtu", "ring_mid.vtu"}) {
    const std::string text = ReadText(dir / vtu);
    EXPECT_NE(text.find("<VTKFile"), std::string::npos) << vtu;
    EXPECT_NE(text.find("displacement_m"), std::string::npos) << vtu;
    // The XML part (the arrays are compressed binary after <AppendedData>).
    EXPECT_EQ(text.substr(0, text.find("<AppendedData")).find("nan"), std::string::npos) << vtu;
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos) << vtu;
  }
  fs::remove_all(dir);
}

// Issue 15: with 16 feet the last theta was written 11.249999999999998 (from
// radians) and combine refused mid-segment. Every feet count of 3..64 writes
// 0 .. 180/feet exactly, and reads back so.
TEST(RingStage, ThetaColumnEndsAtExactlyHalfASegmentForEveryFeetCount) {
  for (int feet = 3; feet <= 64; ++feet) {
    GuideRingSteelParameters steel = testing::ReferenceGuideRingSteel();
    steel.feet = feet;
    steel.load_points = 5;
    steel.elements_per_segment = 8;
    steel.elements_per_foot = 1;
    const SpringTable written = GuideRingK1Table(ComputeGuideRingStiffness(steel), "0123456789abcdef");
    const SpringTable table = ParseSpringTable(FormatSpringTable(written), "k1.csv", {});
    const Eigen::VectorXd theta = table.Column("theta_deg");
    ASSERT_EQ(theta.size(), 5) << feet;
    EXPECT_EQ(theta(0), 0.0) << feet;
    EXPECT_EQ(theta(4), 180.0 / feet) << feet << " feet";
    EXPECT_EQ(theta(2), 180.0 / feet * 2.0 / 4.0) << feet << " feet";
  }
}

TEST(RingStage, InputHashFollowsTheSteelSection) {
  Installation a = ReferenceInstallation();
  Installation b = a;
  b.guide_ring.steel.radius_m = 2.6;
  EXPECT_NE(RingStageInputHash(a), RingStageInputHash(b));
  EXPECT_EQ(RingStageInputHash(a), RingStageInputHash(ReferenceInstallation()));
  // The hash is of the value the stage takes (stages/stage_inputs.h), not of the file's text.
  Installation c = a;
  c.canonical_sections["guide_ring.steel"] = "radius=2.6;feet=12";
  EXPECT_EQ(RingStageInputHash(a), RingStageInputHash(c));
  Installation d = a;
  d.guide_ring.arm_radius_m *= 1.1;  // the cushion's, not the steel ring's
  EXPECT_EQ(RingStageInputHash(a), RingStageInputHash(d));
}

TEST(RingStage, BadSectionWritesNothing) {
  Installation inst = ReferenceInstallation();
  inst.guide_ring.steel.ring_section = "IPE 200";
  const fs::path dir = FreshDirectory("bad");
  EXPECT_THROW(RunRingStage(inst, dir, Log(Log::Level::kQuiet)), InputError);
  EXPECT_FALSE(fs::exists(dir / "guide_ring_k1.csv"));
}

int RunShell(const std::string& command) { return WEXITSTATUS(std::system(command.c_str())); }

TEST(RingCommand, RunsOnTheReferenceAndExplainsUnits) {
  const fs::path dir = FreshDirectory("cli");
  const std::string binary = SIMCHAIR_BINARY;
  const std::string reference = std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/saloberkopf-like.toml";
  ASSERT_EQ(RunShell(binary + " -q ring " + reference + " --out " + dir.string()), 0);
  for (const char* f : {"guide_ring_k1.csv", "ring_theta0.vtu", "ring_mid.vtu"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "guide_ring_k1.svg"));  // the picture is on request
  ASSERT_EQ(RunShell(binary + " -q ring " + reference + " --plot --out " + (dir / "plot").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "plot" / "guide_ring_k1.csv"));
  if (RunShell("command -v gnuplot > /dev/null") == 0) {
    EXPECT_TRUE(fs::exists(dir / "plot" / "guide_ring_k1.svg"));
  }
  ASSERT_EQ(RunShell(binary + " -q ring " + reference + " --no-plot --out " + (dir / "np").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "np" / "guide_ring_k1.csv"));
  EXPECT_FALSE(fs::exists(dir / "np" / "guide_ring_k1.svg"));
  ASSERT_EQ(RunShell(binary + " ring --help > " + (dir / "help.txt").string()), 0);
  const std::string help = ReadText(dir / "help.txt");
  for (const char* word : {"N_per_m", "theta_deg", "radial", "mm", "Pa", "--out"}) {
    EXPECT_NE(help.find(word), std::string::npos) << word;
  }
  // A bad section is an input error (exit 2) naming the key.
  std::string bad = ReadText(reference);
  bad.replace(bad.find("CHS 114.3x5"), 11, "CHS 114.3");
  {
    std::ofstream out(dir / "bad.toml");
    out << bad;
  }
  fs::copy(fs::path(reference).parent_path() / "pulltest", dir / "pulltest", fs::copy_options::recursive);
  ASSERT_EQ(RunShell(binary + " ring " + (dir / "bad.toml").string() + " --out " + (dir / "bad_out").string() + " 2> " +
                (dir / "err.txt").string()),
            2);
  EXPECT_NE(ReadText(dir / "err.txt").find("ring_section"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "bad_out" / "guide_ring_k1.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simchair::guide_ring_stage_test
