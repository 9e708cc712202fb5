// The two-sample statistics against scipy 1.10's values on fixed samples
// (scipy.stats.mannwhitneyu, two-sided, method "auto"; scipy.stats.bootstrap
// with the percentile method and 200000 resamples), computed once with scipy
// and written here.
#include <cmath>

#include <gtest/gtest.h>

#include "base/two_samples.h"

namespace twbmr {
namespace {

const std::vector<double> kSettleA = {2.91, 2.85, 3.02, 2.88, 2.95, 2.79, 3.10, 2.84};
const std::vector<double> kSettleB = {3.05, 2.99, 3.20, 3.01, 2.97, 3.15, 3.08, 3.30};

TEST(MannWhitney, ExactForSmallSamplesWithoutTies) {
  const MannWhitney r = MannWhitneyU(kSettleA, kSettleB);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u, 8.0);
  EXPECT_NEAR(r.p, 0.010411810411810413, 1e-15);
  const MannWhitney small = MannWhitneyU({0.5, 0.7, 0.2}, {0.9, 1.1, 0.3, 1.5, 0.8});
  EXPECT_EQ(small.u, 2.0);
  EXPECT_NEAR(small.p, 0.14285714285714285, 1e-15);
  // The test is symmetric: swapping the samples swaps U for n1 n2 - U.
  const MannWhitney swapped = MannWhitneyU(kSettleB, kSettleA);
  EXPECT_EQ(swapped.u, 64 - 8.0);
  EXPECT_NEAR(swapped.p, r.p, 1e-15);
}

TEST(MannWhitney, NormalWithTieAndContinuityCorrectionsOtherwise) {
  const MannWhitney ties = MannWhitneyU({1, 2, 2, 3, 4, 4, 5, 6}, {2, 4, 5, 6, 6, 7, 8, 9});
  EXPECT_FALSE(ties.exact);
  EXPECT_EQ(ties.u, 11.5);
  EXPECT_NEAR(ties.p, 0.033939460740905474, 1e-12);
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i) x.push_back(1 + i / 11.0);
  for (int i = 0; i < 10; ++i) y.push_back(1.05 + 1.25 * i / 9.0);
  const MannWhitney large = MannWhitneyU(x, y);
  EXPECT_FALSE(large.exact);
  EXPECT_EQ(large.u, 44.0);
  EXPECT_NEAR(large.p, 0.3067620949424035, 1e-12);
}

TEST(MannWhitney, ANeverSettlingRunRanksLast) {
  const MannWhitney r = MannWhitneyU({1, 2, 3}, {4, 5, INFINITY});
  EXPECT_EQ(r.u, 0);
  EXPECT_NEAR(r.p, 0.1, 1e-15);  // 2 / C(6, 3)
}

TEST(Bootstrap, TheMediansIntervalIsScipysPercentileInterval) {
  // scipy gives [2.84, 3.02] with either of two seeds: order statistics of
  // the sample, which a resampled median of 8 values lands on or between.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto [low, high] = BootstrapMedianInterval(kSettleA, 20000, seed);
    EXPECT_NEAR(low, 2.84, 1e-9) << seed;
    EXPECT_NEAR(high, 3.02, 1e-9) << seed;
  }
}

}  // namespace
}  // namespace twbmr
