// The tuner's seeds: no two starts of a tuning share one, whatever their
// stage, start and round.
#include "base/seeds.h"

#include <set>

#include <gtest/gtest.h>

namespace twbmr {
namespace {

TEST(Seeds, EveryStartOfEveryRoundOfEveryStageHasItsOwn) {
  std::set<unsigned long> seen;
  int n = 0;
  for (int stage = 0; stage < 6; ++stage) {
    for (int start = 0; start < 64; ++start) {
      for (int round = 0; round < 8; ++round, ++n) seen.insert(RoundSeed(1, stage, start, round));
    }
  }
  EXPECT_EQ(static_cast<int>(seen.size()), n);
  // The pair a sum of stage * 17 and start would give alike.
  EXPECT_NE(RoundSeed(1, 0, 17, 0), RoundSeed(1, 1, 0, 0));
  // And another tuning seed gives other seeds.
  EXPECT_EQ(seen.count(RoundSeed(2, 0, 0, 0)), 0u);
}

}  // namespace
}  // namespace twbmr
