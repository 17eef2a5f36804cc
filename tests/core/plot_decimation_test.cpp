// EnvelopeRows (core/plot_decimation.h): the kept rows hold every run's
// smallest and largest value of every column, so the plotted envelope and the
// global peaks are those of the full series; first and last rows are kept;
// the count stays within its bound.
#include "core/plot_decimation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace simchair::plot_decimation_test {
namespace {

TEST(PlotDecimation, KeepsEveryRunsExtremesAndBothEnds) {
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Index n = 9458, m = 3;  // a 1 ms passage, three curves
  Eigen::MatrixXd values(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    values(i, 0) = std::sin(0.01 * static_cast<double>(i)) + 0.1 * noise(random);
    values(i, 1) = i == 4321 ? 50.0 : noise(random);  // one isolated spike
    values(i, 2) = -static_cast<double>(i);
  }
  const std::size_t buckets = 400;
  const std::vector<Eigen::Index> rows = EnvelopeRows(values, buckets);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front(), 0);
  EXPECT_EQ(rows.back(), n - 1);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  EXPECT_EQ(std::set<Eigen::Index>(rows.begin(), rows.end()).size(), rows.size());
  EXPECT_LE(rows.size(), buckets * (2 * m + 1) + 1);
  EXPECT_LT(rows.size(), static_cast<std::size_t>(n) / 3);
  EXPECT_NE(std::find(rows.begin(), rows.end(), 4321), rows.end());  // the spike survives

  const Eigen::Index run = (n + static_cast<Eigen::Index>(buckets) - 1) / static_cast<Eigen::Index>(buckets);
  for (Eigen::Index begin = 0; begin < n; begin += run) {
    const Eigen::Index length = std::min(run, n - begin);
    for (Eigen::Index c = 0; c < m; ++c) {
      double kept_min = INFINITY, kept_max = -INFINITY;
      for (const Eigen::Index r : rows) {
        if (r < begin || r >= begin + length) continue;
        kept_min = std::min(kept_min, values(r, c));
        kept_max = std::max(kept_max, values(r, c));
      }
      EXPECT_EQ(kept_min, values.col(c).segment(begin, length).minCoeff()) << "run at " << begin << ", column " << c;
      EXPECT_EQ(kept_max, values.col(c).segment(begin, length).maxCoeff()) << "run at " << begin << ", column " << c;
    }
  }
}

TEST(PlotDecimation, ShortSeriesAreKeptWhole) {
  Eigen::MatrixXd values(5, 1);
  values << 1, 2, 3, 4, 5;
  EXPECT_EQ(EnvelopeRows(values, 400), (std::vector<Eigen::Index>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(EnvelopeRows(Eigen::MatrixXd(0, 2), 10).empty());
  EXPECT_THROW(EnvelopeRows(values, 0), std::invalid_argument);
}

}  // namespace
}  // namespace simchair::plot_decimation_test
