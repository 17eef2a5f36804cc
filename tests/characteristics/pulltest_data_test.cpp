// The pull-test CSV and geometry TOML readers: the bundled files and every
// kind of bad data, each a clear InputError naming file, line, column, value.
#include "characteristics/pulltest_data.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"

namespace simchair::pulltest_data_test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kHeader = "series,rope_tension_N,F_pull_N,gamma_deg,phi_deg,beta_deg\n";

std::string Rows(int n, double tension = 120000.0, int series = 1) {
  std::string text;
  for (int i = 0; i < n; ++i) {
    text += std::to_string(series) + "," + std::to_string(tension) + "," + std::to_string(50.0 * i - 300.0) +
            ",1.0," + std::to_string(0.8 * i - 4.0) + "," + std::to_string(0.7 * i - 3.5) + "\n";
  }
  return text;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParsePullTest(text, "pull.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PullTestData, ReadsTheBundledFiles) {
  const std::string dir = std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/pulltest/";
  const PullTest test = ReadPullTest(dir + "liner-pulltest.csv");
  EXPECT_EQ(test.points.size(), 75u);
  const auto series = test.Series();
  ASSERT_EQ(series.size(), 3u);
  EXPECT_EQ(series[0], std::make_pair(1, 120000.0));
  EXPECT_EQ(series[2], std::make_pair(3, 180000.0));
  EXPECT_EQ(test.points[0].line, 2);
  EXPECT_NEAR(test.points[0].phi_rad, -14.3224 * kDeg, 1e-15);
  EXPECT_NEAR(test.points[0].F_pull_N, -699.41, 1e-12);
  const PullTestGeometry g = ReadPullTestGeometry(dir + "pulltest-geometry.toml");
  EXPECT_EQ(g.G3_N, 1119.62);
  EXPECT_NEAR(g.phi1_rad, 68 * kDeg, 1e-15);
  EXPECT_EQ(g.r2_m, 1.0);  // an integer in the TOML
  EXPECT_EQ(g.l_m, 0.35);
}

TEST(PullTestData, ColumnOrderIsFreeAndCommentsAreSkipped) {
  const PullTest test = ParsePullTest(
      "# a comment\nphi_deg,series,beta_deg,rope_tension_N,gamma_deg,F_pull_N\n\n" + std::string("1.5,2,1.2,1e5,0,10\n") +
          "2.5,2,2.2,1e5,0,20\n3.5,2,3.2,1e5,0,30\n",
      "x.csv", 3);
  ASSERT_EQ(test.points.size(), 3u);
  EXPECT_EQ(test.points[1].series, 2);
  EXPECT_NEAR(test.points[1].phi_rad, 2.5 * kDeg, 1e-15);
  EXPECT_EQ(test.points[1].F_pull_N, 20.0);
}

TEST(PullTestData, TooFewPoints) {
  const std::string e = ErrorOf(kHeader + Rows(5));
  EXPECT_NE(e.find("too few points: 5"), std::string::npos) << e;
}

TEST(PullTestData, ASeriesWithItsTensionMissing) {
  std::string text = kHeader + Rows(10);
  text += "1,,20,1.0,3.0,2.5\n";  // line 12
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("pull.csv:12:3"), std::string::npos) << e;
  EXPECT_NE(e.find("rope_tension_N"), std::string::npos) << e;
  EXPECT_NE(e.find("empty"), std::string::npos) << e;
}

TEST(PullTestData, ASeriesWithTwoTensions) {
  const std::string e = ErrorOf(kHeader + Rows(10) + "1,150000,20,1.0,3.0,2.5\n");
  EXPECT_NE(e.find("pull.csv:12"), std::string::npos) << e;
  EXPECT_NE(e.find("one tension per series"), std::string::npos) << e;
}

TEST(PullTestData, AllPhiEqual) {
  std::string text = kHeader;
  for (int i = 0; i < 10; ++i) text += "1,120000," + std::to_string(10 * i) + ",1.0,2.5,2.0\n";
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("every phi_deg equals 2.5"), std::string::npos) << e;
}

TEST(PullTestData, NonNumericCell) {
  const std::string e = ErrorOf(kHeader + Rows(4) + "1,120000,12.5,1.0,4.0x,3.1\n" + Rows(6));
  EXPECT_NE(e.find("pull.csv:6:19"), std::string::npos) << e;
  EXPECT_NE(e.find("'4.0x'"), std::string::npos) << e;
  EXPECT_NE(e.find("phi_deg"), std::string::npos) << e;
  EXPECT_NE(ErrorOf(kHeader + "1,120000,nan,1,2,3\n" + Rows(9)).find("finite number"), std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "1.5,120000,1,1,2,3\n" + Rows(9)).find("not an integer"), std::string::npos);
}

TEST(PullTestData, WrongCellCountAndHeader) {
  EXPECT_NE(ErrorOf(kHeader + "1,120000,1,1,2\n" + Rows(9)).find("5 cells, the header has 6"), std::string::npos);
  EXPECT_NE(ErrorOf("series,F_pull_N,gamma_deg,phi_deg,beta_deg\n" + Rows(9)).find("lacks column 'rope_tension_N'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("").find("no header"), std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "1,120000,1,1,95,3\n" + Rows(9)).find("outside (-90, 90)"), std::string::npos);
}

std::string GeometryErrorOf(const std::string& text) {
  try {
    ParsePullTestGeometry(text, "g.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kGeometry =
    "G1 = 137.34\nr1 = 0.117\nphi1_deg = 68\nG2 = 441.45\nr2 = 1\nphi2_deg = 1.7\nG3 = 1119.62\n"
    "r2p = 2.05\nphi2s_deg = 2.9\nr3 = 0.3\nr3p = 0.25\nl = 0.35\n";

// Issue 15: a CSV saved by Excel (UTF-8 BOM) was "header lacks column
// 'series'"; a semicolon-separated one the same; duplicated rows were fitted
// silently.
TEST(PullTestData, ExcelByteOrderMarkIsAcceptedAndAnotherDelimiterIsNamed) {
  const PullTest bom = ParsePullTest("\xEF\xBB\xBF" + kHeader + Rows(10), "pull.csv");
  EXPECT_EQ(bom.points.size(), 10u);
  EXPECT_TRUE(bom.warnings.empty());
  std::string semicolons = kHeader + Rows(10);
  for (char& c : semicolons)
    if (c == ',') c = ';';
  const std::string message = ErrorOf(semicolons);
  EXPECT_NE(message.find("pull.csv:1: the header is separated by semicolons (;); expected commas"),
            std::string::npos)
      << message;
  std::string tabs = kHeader;
  for (char& c : tabs)
    if (c == ',') c = '\t';
  EXPECT_NE(ErrorOf(tabs + Rows(10)).find("separated by tabs"), std::string::npos);
}

TEST(PullTestData, DuplicatedRowsAreWarned) {
  const std::string rows = Rows(10);
  const std::string third = rows.substr(0, rows.find('\n') + 1);
  const PullTest test = ParsePullTest(kHeader + rows + third, "pull.csv");
  EXPECT_EQ(test.points.size(), 11u);  // still fitted
  ASSERT_EQ(test.warnings.size(), 1u);
  EXPECT_EQ(test.warnings[0], "pull.csv:12: the same measurement as line 2 (pasted twice?); both rows are fitted, "
                              "so it weighs double");
}

TEST(PullTestData, GeometryErrors) {
  EXPECT_EQ(GeometryErrorOf(kGeometry), "no error");
  std::string e = GeometryErrorOf(kGeometry.substr(0, kGeometry.find("l = ")));
  EXPECT_NE(e.find("key 'l' is missing"), std::string::npos) << e;
  std::string bad = kGeometry;
  bad.replace(bad.find("r3 = 0.3"), 8, "r3 = \"0.3\"");
  e = GeometryErrorOf(bad);
  EXPECT_NE(e.find("g.toml:10:6"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a finite number"), std::string::npos) << e;
  e = GeometryErrorOf(kGeometry + "G4 = 3\n");
  EXPECT_NE(e.find("g.toml:13:6: unknown key 'G4'"), std::string::npos) << e;
  e = GeometryErrorOf("G1 = = 3\n");
  EXPECT_NE(e.find("g.toml:1:"), std::string::npos) << e;
  bad = kGeometry;
  bad.replace(bad.find("G2 = 441.45"), 11, "G2 = -441.4");
  EXPECT_NE(GeometryErrorOf(bad).find("positive weight"), std::string::npos);
}

}  // namespace
}  // namespace simchair::pulltest_data_test
