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

TEST(RobustCost, AProbabilisticRequirementIsPricedAtTheRatioThatFractionMeets) {
  CostSpec spec;
  spec.samples = 4;
  spec.requirements = {{"settle_all", 2.0, 10.0, 0.75}};
  std::vector<RunMetrics> runs(4);
  const double settle[] = {1.0, 3.0, 1.5, 2.2};  // ratios 0.5, 1.5, 0.75, 1.1
  for (int j = 0; j < 4; ++j) runs[j].settle_all = settle[j];
  // 3 of 4 must meet it: the third smallest ratio, 1.1, prices it.
  EXPECT_NEAR(ProbabilisticPenalty(spec, runs), 10 * 0.1, 1e-12);
  runs[1].outcome = Outcome::kFell;  // a fall meets nothing
  EXPECT_NEAR(ProbabilisticPenalty(spec, runs), 10 * 0.1, 1e-12);
  runs[3].outcome = Outcome::kFell;
  EXPECT_NEAR(ProbabilisticPenalty(spec, runs), 10 * (kFallenRequirementRatio - 1), 1e-12);
  spec.requirements[0].probability = 0.5;  // 2 of 4: 0.75 meets
  EXPECT_EQ(ProbabilisticPenalty(spec, runs), 0);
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
