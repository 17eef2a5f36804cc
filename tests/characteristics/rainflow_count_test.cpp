// Rainflow counting (ASTM E1049-85 5.4.4): the standard's worked example
// exactly, constant amplitude, properties of random histories, closed
// histories, bad input.
#include "characteristics/rainflow_count.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "core/error.h"

namespace simchair::rainflow_count_test {
namespace {

std::map<double, double> CountByRange(const std::vector<RainflowCycle>& cycles) {
  std::map<double, double> counts;
  for (const RainflowCycle& c : cycles) counts[c.range] += c.count;
  return counts;
}

// ASTM E1049-85 (2017), Fig. 6 (a) and Table 4 / Fig. 6 (f): the history
// -2, 1, -3, 5, -1, 3, -4, 4, -2 gives ranges 3 (0.5), 4 (1.5), 6 (0.5),
// 8 (1.0), 9 (0.5). The cycles in the order the standard's steps close them
// (Fig. 6 (b)-(e)): half 3, half 4, full 4 (-1..3), half 8 (-3..5), then the
// residue 5..-4, -4..4, 4..-2 as halves.
TEST(RainflowCount, AstmE1049WorkedExampleExactly) {
  const std::vector<double> history = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  std::size_t residue = 0;
  const std::vector<RainflowCycle> cycles = RainflowCount(history, "astm", &residue);
  struct Expected {
    double range, mean, count;
    std::size_t first, last;
  };
  const std::vector<Expected> expected = {{3, -0.5, 0.5, 0, 1}, {4, -1.0, 0.5, 1, 2}, {4, 1.0, 1.0, 4, 5},
                                          {8, 1.0, 0.5, 2, 3},  {9, 0.5, 0.5, 3, 6},  {8, 0.0, 0.5, 6, 7},
                                          {6, 1.0, 0.5, 7, 8}};
  ASSERT_EQ(cycles.size(), expected.size());
  EXPECT_EQ(residue, 3u);
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(cycles[i].range, expected[i].range);  // exact: small integers
    EXPECT_EQ(cycles[i].mean, expected[i].mean);
    EXPECT_EQ(cycles[i].count, expected[i].count);
    EXPECT_EQ(cycles[i].first, expected[i].first);
    EXPECT_EQ(cycles[i].last, expected[i].last);
  }
  const std::map<double, double> table4 = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(CountByRange(cycles), table4);
}

TEST(RainflowCount, IntermediateSamplesAndPlateausDoNotChangeTheCount) {
  // The example with samples on the ramps and a plateau at a peak.
  const std::vector<double> history = {-2, 0, 1, 1, -3, 0, 5, 5, 5, 2, -1, 3, -4, 0, 4, -2};
  const std::map<double, double> table4 = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(CountByRange(RainflowCount(history)), table4);
  EXPECT_EQ(TurningPoints(history), (std::vector<std::size_t>{0, 2, 4, 6, 10, 11, 12, 14, 15}));
}

// A cosine of amplitude a over n whole periods, sampled 64 times a period:
// its turning points are a, -a, a, ..., a: 2n half cycles of range 2a, i.e. n
// cycles, mean = the offset.
TEST(RainflowCount, ConstantAmplitudeCosineGivesNCyclesOfItsRange) {
  const double a = 37.5, offset = 12.0;
  for (const int n : {1, 7, 100}) {
    std::vector<double> history;
    for (int i = 0; i <= 64 * n; ++i) history.push_back(offset + a * std::cos(2.0 * std::numbers::pi * i / 64.0));
    const std::vector<RainflowCycle> cycles = RainflowCount(history);
    double count = 0.0;
    for (const RainflowCycle& c : cycles) {
      EXPECT_NEAR(c.range, 2.0 * a, 1e-12 * a);  // sampled exactly at the extremes (cos(k pi))
      EXPECT_NEAR(c.mean, offset, 1e-12 * a);
      count += c.count;
    }
    EXPECT_DOUBLE_EQ(count, n) << n << " periods";
  }
}

// Every counted cycle removes twice its range from the history's total
// variation (ASTM's step 4 takes out a peak-valley pair inside a larger
// range, step 5 and 6 one range each as a half), so sum 2 n_i r_i = sum |dx|;
// the largest range is max - min; 2 sum n_i = reversals; the residue is a
// chain of ranges that grow and then shrink (diverging, then converging).
TEST(RainflowCount, RandomHistoryReconstructsItsTotalRangeAndResidue) {
  std::mt19937_64 random(20261217);
  std::normal_distribution<double> normal(0.0, 50.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> history(2000 + 97 * trial);
    double x = 0.0;
    for (double& h : history) h = (x = 0.7 * x + normal(random));
    std::size_t residue = 0;
    const std::vector<RainflowCycle> cycles = RainflowCount(history, "random", &residue);
    double variation = 0.0, counted = 0.0, count = 0.0, largest = 0.0;
    for (std::size_t i = 1; i < history.size(); ++i) variation += std::abs(history[i] - history[i - 1]);
    for (const RainflowCycle& c : cycles) {
      counted += 2.0 * c.count * c.range;
      count += c.count;
      largest = std::max(largest, c.range);
      EXPECT_TRUE(c.count == 0.5 || c.count == 1.0);
      EXPECT_LT(c.first, c.last);
    }
    EXPECT_NEAR(counted, variation, 1e-11 * variation);
    const auto [lo, hi] = std::minmax_element(history.begin(), history.end());
    EXPECT_EQ(largest, *hi - *lo);
    EXPECT_DOUBLE_EQ(2.0 * count, static_cast<double>(TurningPoints(history).size() - 1));
    ASSERT_GE(residue, 1u);
    const std::size_t begin = cycles.size() - residue;
    std::size_t i = begin + 1;
    while (i < cycles.size() && cycles[i].range >= cycles[i - 1].range) ++i;  // diverging
    while (i < cycles.size() && cycles[i].range <= cycles[i - 1].range) ++i;  // converging
    EXPECT_EQ(i, cycles.size()) << "residue not diverging-converging";
    for (std::size_t k = begin; k < cycles.size(); ++k) {
      EXPECT_EQ(cycles[k].count, 0.5);
      if (k > begin) {
        EXPECT_EQ(cycles[k].first, cycles[k - 1].last);  // one chain
      }
    }
    EXPECT_EQ(cycles.back().last, TurningPoints(history).back());
  }
}

TEST(RainflowCount, ClosedHistoryIsInvariantToACyclicShift) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-100.0, 100.0);
  std::vector<double> period(301);
  for (double& p : period) p = uniform(random);
  const std::vector<RainflowCycle> reference = MergeEqualCycles(RainflowCountClosed(period));
  double total = 0.0;
  for (const RainflowCycle& c : reference) {
    EXPECT_EQ(c.count, std::round(c.count)) << "a closed history has whole cycles only";
    total += c.count;
  }
  // The period's turning points (as a loop) pair up into cycles.
  EXPECT_GT(total, 50.0);
  for (std::size_t shift = 1; shift < period.size(); shift += 13) {
    std::vector<double> shifted(period.size());
    for (std::size_t i = 0; i < period.size(); ++i) shifted[i] = period[(i + shift) % period.size()];
    const std::vector<RainflowCycle> cycles = MergeEqualCycles(RainflowCountClosed(shifted));
    ASSERT_EQ(cycles.size(), reference.size()) << "shift " << shift;
    for (std::size_t k = 0; k < cycles.size(); ++k) {
      EXPECT_EQ(cycles[k].range, reference[k].range);
      EXPECT_EQ(cycles[k].mean, reference[k].mean);
      EXPECT_EQ(cycles[k].count, reference[k].count);
    }
  }
}

TEST(RainflowCount, DegenerateHistoriesHaveNoCycles) {
  EXPECT_TRUE(RainflowCount(std::vector<double>{}).empty());
  EXPECT_TRUE(RainflowCount(std::vector<double>{3.0}).empty());
  EXPECT_TRUE(RainflowCount(std::vector<double>{3.0, 3.0, 3.0}).empty());
  const std::vector<RainflowCycle> ramp = RainflowCount(std::vector<double>{0.0, 1.0, 2.0});
  ASSERT_EQ(ramp.size(), 1u);
  EXPECT_EQ(ramp[0].range, 2.0);
  EXPECT_EQ(ramp[0].count, 0.5);
}

TEST(RainflowCount, NonFiniteSampleIsAnErrorNamingTheIndex) {
  const std::vector<double> history = {0.0, 1.0, std::nan(""), 2.0};
  try {
    RainflowCount(history, "t.csv: column sigma_MPa");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv: column sigma_MPa: sample 2"), std::string::npos) << e.what();
  }
}

TEST(RainflowCount, HistogramBinsRangesUpToTheLargest) {
  const std::vector<double> history = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  const std::vector<double> bins = RangeHistogram(RainflowCount(history), 3);  // width 3: (0,3], (3,6], (6,9]
  EXPECT_EQ(bins, (std::vector<double>{0.5, 2.0, 1.5}));
}

}  // namespace
}  // namespace simchair::rainflow_count_test
