// Hard requirements follow Deb's rules in the one number every searcher
// compares: any run that meets them costs less than any that misses them,
// among runs that miss them the smaller miss costs less whatever the terms,
// and a fall misses by more than any run that stays up.
#include "objectives/cost.h"

#include <gtest/gtest.h>

namespace twbmr {
namespace {

CostSpec OvershootBound(double bound) {
  CostSpec spec;
  spec.terms = {{"settle_all", 1.0}, {"itae_alpha", 10.0}};
  Requirement q;
  q.metric = "overshoot_alpha";
  q.max = bound;
  q.weight = 1000;
  q.hard = true;
  spec.requirements = {q};
  return spec;
}

RunMetrics Metrics(double settle, double itae, double overshoot) {
  RunMetrics m;
  m.settle_all = settle;
  m.signal[kSigAlpha].itae = itae;
  m.overshoot_alpha = overshoot;
  m.duration = 4;
  m.t_end = 4;
  return m;
}

TEST(HardRequirement, AnySetThatMeetsItRanksBeforeAnyThatMisses) {
  const CostSpec spec = OvershootBound(0.4);
  const double slow_within = ScenarioCost(spec, Metrics(9.0, 500.0, 0.4));  // exactly at the bound: met
  const double fast_past = ScenarioCost(spec, Metrics(1.0, 0.1, 0.4000023));
  EXPECT_LT(slow_within, fast_past);
  EXPECT_DOUBLE_EQ(slow_within, 9.0 + 10.0 * 500.0);  // the terms alone, no penalty
  // Weighted as a penalty of 1000, the run 2.3e-6 past the bound would cost
  // 1.0 + 1.0 + 0.0058 and rank first.
  EXPECT_LT(1.0 + 10.0 * 0.1 + 1000 * (0.4000023 / 0.4 - 1), slow_within);
}

TEST(HardRequirement, AmongSetsThatMissTheSmallerMissRanksFirstWhateverTheTerms) {
  const CostSpec spec = OvershootBound(0.5);
  const double small_miss = ScenarioCost(spec, Metrics(9.0, 500.0, 0.55));  // misses by 10 %
  const double large_miss = ScenarioCost(spec, Metrics(1.0, 0.1, 0.75));    // by 50 %
  EXPECT_LT(small_miss, large_miss);
  EXPECT_NEAR(small_miss, kInfeasibleCost + 0.1, 1e-6);
  EXPECT_NEAR(large_miss, kInfeasibleCost + 0.5, 1e-6);
}

TEST(HardRequirement, AFallMissesByMoreThanAnyRunThatStaysUpAndAnEarlierFallByMoreStill) {
  const CostSpec spec = OvershootBound(0.3);
  RunMetrics late = Metrics(0, 0, 0), early = Metrics(0, 0, 0);
  late.outcome = early.outcome = Outcome::kFell;
  late.t_end = 3.0;
  early.t_end = 0.5;
  // A run that stays up 1.5 rad past 0.3 misses by 4; a fall by 9 and more.
  const double worst_up = ScenarioCost(spec, Metrics(9.0, 500.0, 1.5));
  EXPECT_LT(worst_up, ScenarioCost(spec, late));
  EXPECT_LT(ScenarioCost(spec, late), ScenarioCost(spec, early));
  // Without a hard requirement a fall costs the failure penalty.
  CostSpec soft = spec;
  soft.requirements[0].hard = false;
  EXPECT_DOUBLE_EQ(ScenarioCost(soft, early), soft.failure_penalty * (2.0 - 0.5 / 4.0));
}

}  // namespace
}  // namespace twbmr
