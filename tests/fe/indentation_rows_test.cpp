// OnCommonRows (fe/indentation.h): curves with their own adaptive rows on the
// union of their depths, for the cushion's grid table over approach offsets.
#include <gtest/gtest.h>

#include "fe/indentation.h"

namespace simchair {
namespace {

IndentationCurve CurveOfRows(const std::vector<double>& depth_m, double scale) {
  IndentationCurve c;
  for (double d : depth_m) {
    c.depth_m.push_back(d);
    c.force_N.emplace_back(scale * d * d, -scale * d, 0.0);   // any shape: the rows are what matters
    c.contact_width_m.push_back(10.0 * d);
  }
  return c;
}

// The union of the depths, each curve's rows kept, the added rows on its chords.
TEST(IndentationRows, CommonRowsAreTheUnionAndKeepEachCurveAsReadLinearly) {
  const IndentationCurve a = CurveOfRows({0.0, 0.001, 0.003, 0.008}, 1e9);
  const IndentationCurve b = CurveOfRows({0.0, 0.002, 0.003, 0.005, 0.008}, 2e9);
  const std::vector<IndentationCurve> common = OnCommonRows({a, b});
  ASSERT_EQ(common.size(), 2u);
  const std::vector<double> expected = {0.0, 0.001, 0.002, 0.003, 0.005, 0.008};
  for (const auto& c : common) {
    ASSERT_EQ(c.depth_m.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_DOUBLE_EQ(c.depth_m[i], expected[i]);
  }
  // a's own rows unchanged; its added rows at 2 and 5 mm on its chords 1-3 and 3-8 mm.
  EXPECT_DOUBLE_EQ(common[0].force_N[1].x(), a.force_N[1].x());
  EXPECT_DOUBLE_EQ(common[0].force_N[3].x(), a.force_N[2].x());
  EXPECT_NEAR(common[0].force_N[2].x(), 0.5 * (a.force_N[1].x() + a.force_N[2].x()), 1e-6);
  EXPECT_NEAR(common[0].force_N[4].y(), a.force_N[2].y() + 0.4 * (a.force_N[3].y() - a.force_N[2].y()), 1e-9);
  EXPECT_NEAR(common[0].contact_width_m[4], 0.05, 1e-12);
  // b's own rows unchanged; its added row at 1 mm on its chord 0-2 mm.
  EXPECT_DOUBLE_EQ(common[1].force_N[4].x(), b.force_N[3].x());
  EXPECT_NEAR(common[1].force_N[1].x(), 0.5 * b.force_N[1].x(), 1e-6);
}

}  // namespace
}  // namespace simchair
