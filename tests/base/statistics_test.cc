// Quantiles, the median and the Wilson interval against values worked out
// by hand and from the textbook formula's published examples.
#include "base/statistics.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace twbmr {
namespace {

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
  // Sorted 1..5: the 0.05 quantile sits at position 0.2, between 1 and 2.
  const auto q = Quantiles(std::vector<double>{5, 3, 1, 4, 2}, std::array<double, 3>{0.05, 0.5, 0.95});
  EXPECT_DOUBLE_EQ(q[0], 1.2);
  EXPECT_DOUBLE_EQ(q[1], 3);
  EXPECT_DOUBLE_EQ(q[2], 4.8);
  // "Never" stays never: a quantile among infinities is infinite, not nan.
  const double inf = std::numeric_limits<double>::infinity();
  const auto never = Quantiles(std::vector<double>{1, inf, inf, inf}, std::array<double, 2>{0.5, 1.0});
  EXPECT_EQ(never[0], inf);
  EXPECT_EQ(never[1], inf);
  EXPECT_TRUE(std::isnan(Quantiles(std::vector<double>{}, std::array<double, 1>{0.5})[0]));
}

TEST(Statistics, TheMedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(Median({7, 1, 3}), 3);
}

// Wilson's 95 % interval, (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n):
// 0 of 10 gives [0, 0.2775], 5 of 10 [0.2366, 0.7634], 10 of 10 [0.7225, 1].
TEST(Statistics, TheWilsonIntervalMatchesItsFormulasValues) {
  const auto none = WilsonInterval(0, 10), half = WilsonInterval(5, 10), all = WilsonInterval(10, 10);
  EXPECT_EQ(none.first, 0.0);
  EXPECT_NEAR(none.second, 0.2775, 5e-5);
  EXPECT_NEAR(half.first, 0.2366, 5e-5);
  EXPECT_NEAR(half.second, 0.7634, 5e-5);
  EXPECT_NEAR(all.first, 0.7225, 5e-5);
  EXPECT_EQ(all.second, 1.0);
}

}  // namespace
}  // namespace twbmr
