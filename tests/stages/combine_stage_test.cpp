// The combine stage on small synthetic ring and rubber tables: closed forms
// through the whole stage, the tables' layout and metadata, stale and missing
// inputs.
#include "stages/combine_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include <unistd.h>

#include "core/error.h"
#include "core/spring_table.h"
#include "stages/combine_parts.h"
#include "stages/ring_stage.h"
#include "stages/table_contract.h"
#include "stages/rubber_stage.h"

namespace simchair::combine_stage_test {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

// k1 over the half segment, linear in theta so that interpolation is exact:
// softest (radially) at mid-segment, with a coupling term k_rz = k_zr.
Eigen::Matrix2d K1(double theta_deg) {
  Eigen::Matrix2d k;
  k << 8.0e6 - 3.0e5 * theta_deg, -1.0e6 + 2.0e4 * theta_deg, -1.0e6 + 2.0e4 * theta_deg, 6.0e6;
  return k;
}
constexpr double kRubber_N_per_m = 1.5e6;  // linear, horizontal cushion
constexpr double kInsert_N_per_m = 3.0e6;  // linear insert

Installation TestInstallation(const fs::path& dir) {
  Installation inst;
  inst.source = dir / "lift.toml";
  inst.hold_down_ring.lever_m = 0.18;
  inst.hold_down_ring.contact_angle_rad = -11.0 * kDeg;
  inst.guide_ring.steel.feet = 12;
  inst.guide_ring.position_rad = 7.5 * kDeg;
  inst.guide_ring.approach_offsets_m = {-0.02, 0.0, 0.02};
  return inst;
}

void WriteInputs(const Installation& inst, const fs::path& dir, const std::vector<double>& offsets = {-0.02, 0.0, 0.02},
                 std::string ring_hash = "", std::string rubber_hash = "") {
  if (ring_hash.empty()) ring_hash = RingStageInputHash(inst);
  if (rubber_hash.empty()) rubber_hash = RubberStageInputHash(inst);
  SpringTable k1;
  k1.columns = {"theta_deg", "k_rr_N_per_m", "k_rz_N_per_m", "k_zr_N_per_m", "k_zz_N_per_m"};
  k1.values.resize(16, 5);
  for (int i = 0; i < 16; ++i) {
    const Eigen::Matrix2d k = K1(i);
    k1.values.row(i) << i, k(0, 0), k(0, 1), k(1, 0), k(1, 1);
  }
  k1.metadata = NewTableMetadata("simchair ring", ring_hash);
  WriteSpringTable(dir / "guide_ring_k1.csv", k1);

  SpringTable insert;
  insert.columns = {"depth_m", "force_N", "contact_width_m"};
  insert.values.resize(11, 3);
  for (int i = 0; i < 11; ++i) insert.values.row(i) << 0.001 * i, kInsert_N_per_m * 0.001 * i, 0.002 * i;
  insert.metadata = NewTableMetadata("simchair rubber", rubber_hash);
  WriteSpringTable(dir / "hold_down_insert.csv", insert);

  SpringTable cushion;
  cushion.columns = {"offset_m", "depth_m", "F_h_N", "F_v_N", "F_res_N", "alpha_deg", "contact_width_m"};
  const int rows = 21;
  cushion.values.resize(rows * static_cast<Eigen::Index>(offsets.size()), 7);
  for (std::size_t o = 0; o < offsets.size(); ++o) {
    for (int i = 0; i < rows; ++i) {
      const double d = 0.015 * i / (rows - 1);
      // Off-centre approaches get a vertical component (the tube's slope).
      const double F_h = kRubber_N_per_m * d, F_v = -10.0 * offsets[o] * F_h;
      const double alpha = std::hypot(F_h, F_v) > 0 ? std::atan2(F_h, F_v) / kDeg : 90.0;
      cushion.values.row(static_cast<Eigen::Index>(o) * rows + i) << offsets[o], d, F_h, F_v, std::hypot(F_h, F_v),
          alpha, 0.001;
    }
  }
  cushion.metadata = NewTableMetadata("simchair rubber", rubber_hash);
  WriteSpringTable(dir / "guide_ring_cushion.csv", cushion);
}

fs::path FreshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("simchair_combine_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CombineStage, SeriesConnectionThroughTheWholeStage) {
  const fs::path dir = FreshDirectory("series");
  const Installation inst = TestInstallation(dir);
  WriteInputs(inst, dir);
  RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet));

  TableReadOptions options;
  options.required_columns = {"depth_m", "F_res_N", "alpha_deg", "F_h_N", "F_v_N"};
  const SpringTable effective = ReadSpringTable(dir / "guide_ring_effective.csv", options);
  EXPECT_EQ(effective.metadata.input_hash, CombineStageInputHash(inst, CombineInputs::InDirectory(dir)));
  ASSERT_NE(effective.metadata.Find("position_deg"), nullptr);
  // A single policy token, as the dynamics reads it.
  ASSERT_NE(effective.metadata.Find("out_of_range"), nullptr);
  EXPECT_EQ(*effective.metadata.Find("out_of_range"), "linear_extension");
  // Closed form at 7.5 deg: 1/k = (k1^-1)_rr + 1/k2, the coupled ring's radial
  // compliance with its vertical free.
  const double compliance = K1(7.5).inverse()(0, 0) + 1.0 / kRubber_N_per_m;
  const Eigen::VectorXd D = effective.Column("depth_m"), F_h = effective.Column("F_h_N");
  ASSERT_GE(D.size(), 41);
  EXPECT_EQ(D(0), 0.0);
  // Past the rubber's last depth (0.015 m) the rubber is locked and the ring
  // k1 alone takes the arm further (issue 26): F = F_e + (D - D_e) / (k1^-1)_rr.
  ASSERT_NE(effective.metadata.Find("steel_from_depth_m"), nullptr);
  const double D_e = std::stod(*effective.metadata.Find("steel_from_depth_m"));
  EXPECT_NEAR(D_e, 0.015 * kRubber_N_per_m * compliance, 1e-14);
  const double F_e = D_e / compliance;
  int on_steel = 0;
  for (Eigen::Index i = 1; i < D.size(); ++i) {
    const double expected = D(i) <= D_e * (1.0 + 1e-10) ? D(i) / compliance : F_e + (D(i) - D_e) / K1(7.5).inverse()(0, 0);
    EXPECT_NEAR(F_h(i), expected, 1e-9 * F_h(i)) << i;
    EXPECT_NEAR(effective.Column("alpha_deg")(i), 90.0, 1e-9);
    if (D(i) > D_e) {
      ++on_steel;
      EXPECT_DOUBLE_EQ(effective.Column("rubber_depth_m")(i), 0.015) << i;
    }
  }
  // 8 graded rows past the softest position's end (mid-segment), as far again
  // as the rubber went, and the rows between this position's end and that one.
  EXPECT_GE(on_steel, 8);
  EXPECT_GE(D(D.size() - 1), D_e + 0.015);

  // The grid over the load positions: foot .. mid-segment, same depths.
  TableReadOptions grid_options;
  grid_options.required_columns = {"position_deg", "depth_m", "F_res_N", "alpha_deg", "F_h_N", "F_v_N"};
  grid_options.layout = TableLayout::kGrid;
  const SpringTable grid = ReadSpringTable(dir / "guide_ring_effective_grid.csv", grid_options);
  ASSERT_EQ(grid.values.rows(), 16 * D.size());
  for (int p : {0, 15}) {
    const double c = K1(p).inverse()(0, 0) + 1.0 / kRubber_N_per_m;
    const Eigen::Index row = p * D.size() + 40;  // on the rubber at every position (41 rows to the shallowest end)
    EXPECT_EQ(grid.values(row, 0), p);
    EXPECT_NEAR(grid.values(row, 4), grid.values(row, 1) / c, 1e-9 * grid.values(row, 4));
  }

  // Hold-down ring: M = k lever^2 (phi_c - phi) for a linear insert.
  TableReadOptions hd_options;
  hd_options.required_columns = {"phi_rad", "M_Nm"};
  const SpringTable hd = ReadSpringTable(dir / "hold_down_ring.csv", hd_options);
  const Eigen::VectorXd phi = hd.Column("phi_rad"), M = hd.Column("M_Nm");
  EXPECT_DOUBLE_EQ(phi(phi.size() - 1), -11.0 * kDeg);
  EXPECT_EQ(M(M.size() - 1), 0.0);
  // Past the insert's 10 mm the rubber is locked and the force rises with the
  // steel (issue 26, default hold_down_ring.steel_stiffness 4e7 N/m), 8 rows
  // out to 20 mm: M = lever (F(10 mm) + k_steel (d - 10 mm)).
  EXPECT_NEAR(phi(0), -11.0 * kDeg - 0.02 / 0.18, 1e-15);
  ASSERT_NE(hd.metadata.Find("steel_from_depth_m"), nullptr);
  EXPECT_DOUBLE_EQ(std::stod(*hd.metadata.Find("steel_from_depth_m")), 0.01);
  EXPECT_DOUBLE_EQ(std::stod(*hd.metadata.Find("steel_stiffness_N_per_m")), 4.0e7);
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    const double d = 0.18 * (-11.0 * kDeg - phi(i));
    const double F = d <= 0.01 + 1e-12 ? kInsert_N_per_m * d : kInsert_N_per_m * 0.01 + 4.0e7 * (d - 0.01);
    EXPECT_NEAR(M(i), 0.18 * F, 1e-9 * M(0)) << i;
  }
  EXPECT_EQ(phi.size(), 11 + 8);
  ASSERT_NE(hd.metadata.Find("out_of_range"), nullptr);
  EXPECT_EQ(*hd.metadata.Find("out_of_range"), "linear_extension");
  ASSERT_NE(hd.metadata.Find("note"), nullptr);
  EXPECT_NE(hd.metadata.Find("note")->find("taken as rigid"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "guide_ring_effective.svg"));
  EXPECT_TRUE(fs::exists(dir / "hold_down_ring.svg"));
  fs::remove_all(dir);
}

TEST(CombineStage, OffsetZeroIsInterpolatedBetweenApproaches) {
  const fs::path dir = FreshDirectory("offsets");
  const Installation inst = TestInstallation(dir);
  WriteInputs(inst, dir, {-0.01, 0.03});  // F_v = -10 o F_h: at 0 interpolated to F_v = 0
  RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet));
  const SpringTable effective = ReadSpringTable(dir / "guide_ring_effective.csv", {});
  const double compliance = K1(7.5).inverse()(0, 0) + 1.0 / kRubber_N_per_m;
  // The last row on the rubber (the steel's rows follow it, issue 26).
  const double D_e = std::stod(*effective.metadata.Find("steel_from_depth_m"));
  Eigen::Index last = 0;
  while (last + 1 < effective.values.rows() && effective.Column("depth_m")(last + 1) <= D_e) ++last;
  ASSERT_GT(last, 30);
  EXPECT_NEAR(effective.Column("F_h_N")(last), effective.Column("depth_m")(last) / compliance,
              1e-9 * effective.Column("F_h_N")(last));
  EXPECT_NEAR(effective.Column("F_v_N")(last), 0.0, 1e-6);
  EXPECT_NEAR(effective.Column("F_v_N")(effective.values.rows() - 1), 0.0, 1e-6);
  fs::remove_all(dir);

  const fs::path dir2 = FreshDirectory("no_zero");
  WriteInputs(inst, dir2, {0.01, 0.03});
  try {
    RunCombineStage(inst, CombineInputs::InDirectory(dir2), dir2, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not include 0"), std::string::npos) << e.what();
  }
  fs::remove_all(dir2);
}

TEST(CombineStage, StaleAndMissingTablesNameTheCommand) {
  const fs::path dir = FreshDirectory("stale");
  const Installation inst = TestInstallation(dir);
  WriteInputs(inst, dir, {-0.02, 0.0, 0.02}, "0123456789abcdef");
  try {
    RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("guide_ring_k1.csv: stale"), std::string::npos) << m;
    EXPECT_NE(m.find("rerun `simchair ring " + (dir / "lift.toml").string() + " --out " + dir.string() + "`"),
              std::string::npos)
        << m;
  }
  EXPECT_FALSE(fs::exists(dir / "guide_ring_effective.csv"));
  WriteInputs(inst, dir, {-0.02, 0.0, 0.02}, "", "fedcba9876543210");
  try {
    RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rerun `simchair rubber"), std::string::npos) << e.what();
  }
  fs::remove(dir / "guide_ring_cushion.csv");
  WriteInputs(inst, dir);
  fs::remove(dir / "guide_ring_cushion.csv");
  try {
    RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("guide_ring_cushion.csv: not found; run `simchair rubber"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// Issue 15: a k1 table whose theta was written from radians ends a rounding
// below 180/feet (11.249999999999998 for 16 feet); the default load position,
// mid-segment, is still inside it, for every feet count.
TEST(CombineStage, MidSegmentWithinRoundingOfTheK1TableEndIsAccepted) {
  for (const int feet : {3, 4, 8, 13, 16, 32, 64}) {
    const fs::path dir = FreshDirectory("feet" + std::to_string(feet));
    Installation inst = TestInstallation(dir);
    inst.guide_ring.steel.feet = feet;
    inst.guide_ring.position_rad = 180.0 / feet * kDeg;  // the reader's default
    WriteInputs(inst, dir);
    TableReadOptions k1_read;
    k1_read.required_columns = {"theta_deg"};
    SpringTable k1 = ReadSpringTable(dir / "guide_ring_k1.csv", k1_read);
    const Eigen::Index n = k1.values.rows();
    for (Eigen::Index i = 0; i < n; ++i)
      k1.values(i, 0) = (std::numbers::pi / feet) * static_cast<double>(i) / static_cast<double>(n - 1) / kDeg;
    WriteSpringTable(dir / "guide_ring_k1.csv", k1);
    EXPECT_NO_THROW(RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet)))
        << feet << " feet";
    EXPECT_TRUE(fs::exists(dir / "guide_ring_effective.csv")) << feet;
    fs::remove_all(dir);
  }
  // Beyond rounding the range check still holds: the table covers 0 .. 15 deg.
  const fs::path dir = FreshDirectory("beyond");
  Installation inst = TestInstallation(dir);
  inst.guide_ring.steel.feet = 8;  // mid-segment 22.5 deg
  inst.guide_ring.position_rad = 22.5 * kDeg;
  WriteInputs(inst, dir);
  EXPECT_THROW(RunCombineStage(inst, CombineInputs::InDirectory(dir), dir, Log(Log::Level::kQuiet)), InputError);
  fs::remove_all(dir);
}

TEST(CombineStage, InputHashFollowsWhatCombineReads) {
  const fs::path dir = FreshDirectory("hash");
  const Installation a = TestInstallation(dir);
  const CombineInputs inputs = CombineInputs::InDirectory(dir);
  // The hash follows the file's text of the keys combine declares
  // (stages/stage_descriptor.h): a hand-made installation gives it as a file would.
  Installation b = a;
  b.hold_down_ring.lever_m = 0.2;
  b.canonical_sections["hold_down_ring.lever"] = "0.2";
  EXPECT_NE(CombineStageInputHash(a, inputs), CombineStageInputHash(b, inputs));
  Installation c = a;
  c.guide_ring.position_rad = 3.0 * kDeg;
  c.canonical_sections["guide_ring.position_deg"] = "3.0";
  EXPECT_NE(CombineStageInputHash(a, inputs), CombineStageInputHash(c, inputs));
  Installation d = a;
  d.canonical_sections["guide_ring.contact_height"] = "-0.8";  // simulate's, not combine's
  EXPECT_EQ(CombineStageInputHash(a, inputs), CombineStageInputHash(d, inputs));
  const std::string before = CombineStageInputHash(a, inputs);
  WriteInputs(a, dir);
  EXPECT_NE(CombineStageInputHash(a, inputs), before);
  fs::remove_all(dir);
}

// Each effective column holds its own quantity (a name swapped in
// EffectiveColumnsByName would put F_h under F_v): F = (300, 400) N gives
// F_res 500 N and alpha = atan2(3, 4); blocks stack under their grid value.
TEST(CombineStage, EffectiveColumnsCarryTheQuantityTheyName) {
  SeriesSpring::Solution s;
  s.arm_depth_m = 0.012;
  s.rubber_depth_m = 0.009;
  s.u_ring_m = Eigen::Vector2d(1e-3, -2e-4);
  s.F_arm_N = Eigen::Vector2d(300.0, 400.0);
  SeriesSpring::Solution none;  // no contact: alpha 90 deg by convention
  const combine::EffectiveCurve a{{s, none}}, b{{none, s}};
  const SpringTable t = GuideRingEffectiveGridContract().TableOf(
      combine::EffectiveColumnsByName("position_deg", {0.0, 11.25}, {a, b}));
  ASSERT_EQ(t.values.rows(), 4);
  EXPECT_EQ(t.Column("position_deg"), (Eigen::Vector4d(0.0, 0.0, 11.25, 11.25)));
  for (const Eigen::Index r : {Eigen::Index{0}, Eigen::Index{3}}) {
    EXPECT_EQ(t.Column("depth_m")(r), 0.012);
    EXPECT_EQ(t.Column("rubber_depth_m")(r), 0.009);
    EXPECT_EQ(t.Column("F_h_N")(r), 300.0);
    EXPECT_EQ(t.Column("F_v_N")(r), 400.0);
    EXPECT_NEAR(t.Column("F_res_N")(r), 500.0, 1e-12);
    EXPECT_NEAR(t.Column("alpha_deg")(r), std::atan2(3.0, 4.0) * 180.0 / std::numbers::pi, 1e-12);
    EXPECT_EQ(t.Column("ring_u_r_m")(r), 1e-3);
    EXPECT_EQ(t.Column("ring_u_z_m")(r), -2e-4);
  }
  EXPECT_EQ(t.Column("alpha_deg")(1), 90.0);
  EXPECT_EQ(t.Column("F_res_N")(2), 0.0);
  const SpringTable here = GuideRingEffectiveContract().TableOf(combine::EffectiveColumnsByName("", {}, {a}));
  EXPECT_EQ(here.columns, GuideRingEffectiveContract().columns);
  EXPECT_EQ(here.Column("F_v_N")(0), 400.0);
}

}  // namespace
}  // namespace simchair::combine_stage_test
