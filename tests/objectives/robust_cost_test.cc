// Robust costs of docs/model.md §11: a scenario's cost over plant samples is the
// mean, worst or CVaR of the costs of its samples, plus the penalty of the
// requirements that need only a fraction of the samples.
#include "objectives/objective.h"

#include <gtest/gtest.h>

#include "core/uncertainty.h"

namespace twbmr {
namespace {

Gains Start() { return {0.72, 3.3, 0.0125, 0.012, 3.4, 0.0157, 2.07, 11.8, 1.04, 1.28, 14.6, 0.138, 0.14}; }

Scenario Balance(double alpha) {
  Scenario sc;
  sc.name = "balance";
  sc.duration = 4;
  sc.initial[kAlpha] = alpha;
  return sc;
}

TEST(RobustCost, AggregatesAreTheMeanTheWorstAndTheMeanOfTheWorstTail) {
  CostSpec spec;
  const std::vector<double> costs = {4, 1, 9, 2, 7};
  spec.aggregate = Aggregate::kMean;
  EXPECT_DOUBLE_EQ(AggregateCosts(spec, costs), 23.0 / 5);
  spec.aggregate = Aggregate::kWorst;
  EXPECT_DOUBLE_EQ(AggregateCosts(spec, costs), 9);
  spec.aggregate = Aggregate::kCvar;
  spec.cvar_alpha = 0.4;  // ceil(0.4 * 5) = 2 worst: 9 and 7
  EXPECT_DOUBLE_EQ(AggregateCosts(spec, costs), 8);
  spec.cvar_alpha = 0.5;  // ceil(2.5) = 3: 9, 7, 4
  EXPECT_DOUBLE_EQ(AggregateCosts(spec, costs), 20.0 / 3);
}

// The Wilson score interval's lower bound at 95 %, written out here.
double WilsonLower(double k, double n) {
  const double z = 1.959963984540054, p = k / n;
  return (p + z * z / (2 * n) - z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n))) / (1 + z * z / n);
}

TEST(RobustCost, AProbabilityIsHeldWithTheMarginItsSampleCountSupports) {
  // 16 samples cannot show 0.95 (16 of 16 give a lower bound of 0.81): all must meet it.
  EXPECT_EQ(SamplesToMeet(0.95, 16), 16);
  EXPECT_LT(WilsonLower(16, 16), 0.95);
  // 400 samples can: the smallest count whose lower bound reaches 0.9.
  const int k = SamplesToMeet(0.9, 400);
  EXPECT_GE(WilsonLower(k, 400), 0.9);
  EXPECT_LT(WilsonLower(k - 1, 400), 0.9);
  EXPECT_GT(k, 360);  // more than the plain 90 % of the samples
}

TEST(RobustCost, AProbabilisticRequirementIsPricedAtTheRatioItsMarginAsks) {
  CostSpec spec;
  spec.samples = 40;
  spec.requirements = {{"settle_all", 2.0, 10.0, 0.5}};
  std::vector<RunMetrics> runs(40);
  for (int j = 0; j < 40; ++j) runs[j].settle_all = 0.05 * (j + 1);  // ratios 0.025 .. 1.0
  runs[39].settle_all = 3.0;                                            // ratio 1.5
  // 27 of 40 must meet it (WilsonLower(27, 40) = 0.52): the 27th ratio, 0.675, meets.
  ASSERT_EQ(SamplesToMeet(0.5, 40), 27);
  EXPECT_EQ(ProbabilisticPenalty(spec, runs), 0);
  spec.requirements[0].max = 1.0;  // ratios doubled: the 27th is 1.35
  EXPECT_NEAR(ProbabilisticPenalty(spec, runs), 10 * 0.35, 1e-12);
  for (int j = 0; j < 14; ++j) runs[j].outcome = Outcome::kFell;  // a fall meets nothing: 26 stand
  EXPECT_NEAR(ProbabilisticPenalty(spec, runs), 10 * (kFallenRequirementRatio - 1), 1e-12);
}

TEST(RobustCost, ASampledCostIsTheAggregateOfEachSampleCostedAlone) {
  Uncertainty u;
  u.seed = 4;
  ParameterDistribution c;
  c.param = PlantParamIndex("c");
  c.kind = ParameterDistribution::Kind::kUniform;
  c.lower = 0.5;
  c.upper = 1.5;
  u.parameters = {c};
  const int n = 6;
  CostSpec spec;
  spec.scenarios = {"balance", "tilted"};
  spec.terms = {{"settle_all", 1.0}, {"itae_alpha", 0.5}};
  spec.requirements = {{"overshoot_alpha", 0.3, 20.0, 1.0}};
  spec.samples = n;
  spec.aggregate = Aggregate::kWorst;
  std::vector<Scenario> runs;
  std::vector<double> expected(2, 0.0);
  CostSpec one = spec;
  one.samples = 0;
  for (int i = 0; i < 2; ++i) {
    Scenario base = Balance(i == 0 ? 0.5 : 0.8);
    base.name = spec.scenarios[i];
    for (int j = 0; j < n; ++j) {
      runs.push_back(SampleScenario(base, DrawParameters(u, PlantParams{}, j, Stream::kTuning), j, Stream::kTuning));
      // Each sample alone, through the single-plant cost.
      one.scenarios = {base.name};
      const double alone = Objective(PlantParams{}, one, {runs.back()}).Evaluate(Start()).cost;
      expected[i] = std::max(expected[i], alone);
    }
  }
  const Evaluation ev = Objective(PlantParams{}, spec, runs).Evaluate(Start());
  EXPECT_NEAR(ev.cost, expected[0] + expected[1], 1e-9 * ev.cost);
  ASSERT_EQ(ev.metrics.size(), 2u);
  // The samples really differ: c spans 0.5 to 1.5.
  EXPECT_NE(runs[0].plant.c, runs[1].plant.c);
}

}  // namespace
}  // namespace twbmr
