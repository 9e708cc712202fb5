#include "tuner/tuner.h"

#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "base/interrupt.h"
#include "core/lanes.h"
#include "objectives/objective.h"
#include "io/job_reader.h"
#include "tests/recorded_cost.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

// The small job on the first 2 s of its balance: the search machinery
// these tests hold is the same on a shorter run, which costs less.
Job SmallJob() {
  Job job = LoadJob(kSource + "/tests/data/tune_small.yaml");
  job.scenarios[0].duration = 2.0;
  return job;
}

TuneResult TuneWith(const Job& job, int threads) {
  TuneOptions o;
  o.threads = threads;
  o.seed = job.tuning->seed;
  o.progress = false;
  return Tune(job, *job.tuning, o);
}

// The cost the tuner reports for its set is what the set's recorded run
// costs, and at least 10 % below the starting set's.
TEST(Tuner, TheReportedCostIsTheTunedSetsRecordedRunsAndBeatsTheStart) {
  const Job job = SmallJob();
  const TuneResult r = TuneWith(job, 2);
  const CostSpec& spec = job.tuning->stages[0].cost;
  const std::vector<Scenario> scenarios = ResolveScenarios(job, spec);
  const double tuned = CostFromRecordedRows(job.plant, spec, scenarios, r.best);
  EXPECT_NEAR(r.final_cost, tuned, 1e-9 * tuned);
  EXPECT_LT(tuned, 0.9 * CostFromRecordedRows(job.plant, spec, scenarios, *job.gains));
}

// The job's 4 starts served by 2 or 3 workers (the workers take the
// requests in turn) and by 4 (each start evaluates its own) give the one
// thread's result, history and all.
TEST(Tuner, SameSeedGivesIdenticalHistoriesWhateverTheThreadCount) {
  const Job job = SmallJob();
  ASSERT_EQ(job.tuning->stages[0].starts, 4);
  const TuneResult one = TuneWith(job, 1);
  for (int threads : {2, 3, 4}) {
    const TuneResult r = TuneWith(job, threads);
    EXPECT_EQ(one.best.ToArray(), r.best.ToArray()) << threads;
    EXPECT_EQ(one.evaluations, r.evaluations) << threads;
    ASSERT_EQ(one.history.size(), r.history.size()) << threads;
    for (std::size_t i = 0; i < one.history.size(); ++i) {
      ASSERT_EQ(one.history[i].z, r.history[i].z) << threads << " threads, row " << i;
      ASSERT_EQ(one.history[i].cost, r.history[i].cost) << threads << " threads, row " << i;
    }
  }
}

// The first point each start evaluates, by start.
std::map<int, std::vector<double>> FirstPoints(const TuneResult& r) {
  std::map<int, std::vector<double>> first;
  for (const HistoryRow& h : r.history) {
    if (h.stage == 0 && h.evaluation == 0) first[h.start] = h.z;
  }
  return first;
}

TEST(Tuner, TheSeedPlacesTheStartsAndTheSameSeedRepeatsThem) {
  Job job = SmallJob();
  const TuneResult a = TuneWith(job, 2);
  const TuneResult again = TuneWith(job, 1);
  job.tuning->seed = 4;
  const TuneResult b = TuneWith(job, 2);
  const auto pa = FirstPoints(a), pb = FirstPoints(b);
  ASSERT_EQ(pa.size(), static_cast<std::size_t>(job.tuning->stages[0].starts));
  EXPECT_EQ(pa.at(0), pb.at(0));  // start 0 is the job's gains, whatever the seed
  for (const auto& [start, z] : pa) {
    if (start == 0) continue;
    for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NE(z[i], pb.at(start)[i]) << "start " << start;
  }
  EXPECT_EQ(pa, FirstPoints(again));
  EXPECT_EQ(a.best.ToArray(), again.best.ToArray());
}

TEST(Tuner, RespectsBoundsAndKeepsFrozenGains) {
  const Job job = SmallJob();
  const TuneResult r = TuneWith(job, 2);
  const auto start = job.gains->ToArray();
  const auto best = r.best.ToArray();
  const StageSpec& stage = job.tuning->stages[0];
  std::vector<bool> free(kNumGains, false);
  for (const GainBound& b : stage.free) {
    free[b.gain_index] = true;
    EXPECT_GE(best[b.gain_index], b.lower) << kGainNames[b.gain_index];
    EXPECT_LE(best[b.gain_index], b.upper) << kGainNames[b.gain_index];
  }
  for (int i = 0; i < kNumGains; ++i) {
    if (!free[i]) {
      EXPECT_EQ(best[i], start[i]) << kGainNames[i];
    }
  }
}

TEST(Objective, FailedRunsRankByHowLongTheyStayedUp) {
  CostSpec spec;
  spec.terms = {{"settle_all", 1}};
  RunMetrics early, late, up;
  early.outcome = late.outcome = Outcome::kFell;
  early.duration = late.duration = up.duration = 10;
  early.t_end = 0.5;
  late.t_end = 4;
  up.settle_all = 10;
  EXPECT_GT(ScenarioCost(spec, early), ScenarioCost(spec, late));
  EXPECT_GT(ScenarioCost(spec, late), ScenarioCost(spec, up));
}

TEST(Objective, RequirementsAddNothingWhenMetAndGrowPastTheirBound) {
  CostSpec spec;
  spec.requirements = {{"overshoot_alpha", 0.4, 10}};
  RunMetrics m;
  m.overshoot_alpha = 0.4;
  EXPECT_DOUBLE_EQ(ScenarioCost(spec, m), 0.0);
  m.overshoot_alpha = 0.6;
  EXPECT_NEAR(ScenarioCost(spec, m), 10 * 0.5, 1e-12);
  EXPECT_NEAR(RequirementRatios(spec, m)[0], 1.5, 1e-12);
}

TEST(Objective, PrunesAboveTheBoundWithALowerBound) {
  const Job job = SmallJob();
  const CostSpec& spec = job.tuning->stages[0].cost;
  const Objective objective(job.plant, spec, ResolveScenarios(job, spec));
  const Evaluation full = objective.Evaluate(*job.gains);
  ASSERT_FALSE(full.pruned);
  const Evaluation pruned = objective.Evaluate(*job.gains, 0.5 * full.cost);
  EXPECT_TRUE(pruned.pruned);
  EXPECT_GT(pruned.cost, 0.5 * full.cost);
  EXPECT_LE(pruned.cost, full.cost);
  EXPECT_FALSE(objective.Evaluate(*job.gains, full.cost).pruned);
}

// A stage may free the boundary layer beside the gains: the set it returns
// carries the layer, within its bounds, and costs what the stage reported
// when evaluated with that layer, and a later stage keeps it.
TEST(Tuner, AStageThatFreesTheBoundaryLayerTunesItAndLaterStagesKeepIt) {
  Job job = SmallJob();
  StageSpec& stage = job.tuning->stages[0];
  stage.free.push_back({kFreeBoundaryLayer, 0.001, 1.0, true});
  StageSpec gains_only = stage;
  gains_only.name = "gains_only";
  gains_only.free.pop_back();
  job.tuning->stages.push_back(gains_only);
  const TuneResult r = TuneWith(job, 2);
  ASSERT_TRUE(r.options_tuned);
  EXPECT_GE(r.best_set.boundary_layer, 0.001);
  EXPECT_LE(r.best_set.boundary_layer, 1.0);
  EXPECT_NE(r.best_set.boundary_layer, job.controller.boundary_layer);
  const Objective objective(job.plant, gains_only.cost, ResolveScenarios(job, gains_only.cost));
  EXPECT_DOUBLE_EQ(objective.Evaluate(r.best_set).cost, r.stages.back().cost);
  // Without its layer the same gains are another controller.
  EXPECT_NE(objective.Evaluate(r.best).cost, r.stages.back().cost);
}

}  // namespace
}  // namespace twbmr

namespace twbmr {
namespace {

// Each global method, NLopt's and pagmo's, spends exactly its budget, with
// a screening design before it and a population that does not divide it:
// the stage's evaluations are StageBudget's, never more (DIRECT and CRS2
// may overrun NLopt's own maxeval; pagmo's generations overrun a budget
// that is not a multiple of the population).
TEST(Tuner, AStageSpendsExactlyItsEvaluationBudget) {
  for (const char* algorithm : {"GN_CRS2_LM", "GN_DIRECT_L", "GN_ISRES", "cmaes", "sade", "pso_gen"}) {
    Job job = SmallJob();
    StageSpec& stage = job.tuning->stages[0];
    stage.optimizers.resize(1);
    stage.optimizers[0].algorithm = algorithm;
    stage.optimizers[0].max_evals = 37;
    stage.optimizers[0].population = 8;
    stage.starts = 3;
    stage.screen = 11;
    const TuneResult r = TuneWith(job, 2);
    ASSERT_EQ(r.stages.size(), 1u);
    EXPECT_EQ(StageBudget(stage), 11 + 3 * 37);
    EXPECT_EQ(r.stages[0].evaluations, StageBudget(stage)) << algorithm;
    EXPECT_EQ(static_cast<long>(r.history.size()), StageBudget(stage)) << algorithm;
  }
}

// Stopped exactly at a stage boundary: the result is the finished stage's,
// with its finite cost, not an empty next stage's inf.
TEST(Tuner, AStopAtAStageBoundaryKeepsTheFinishedStagesFiniteCost) {
  Job job = SmallJob();
  StageSpec again = job.tuning->stages[0];
  again.name = "again";
  job.tuning->stages.push_back(again);
  TuneOptions o;
  o.threads = 1;
  o.seed = job.tuning->seed;
  // The first stage's evaluations when nothing stops it (its local searches
  // may end on their tolerance before the budget).
  const int first = Tune(job, *job.tuning, o).stages[0].evaluations;
  ASSERT_LE(first, StageBudget(job.tuning->stages[0]));
  o.stop_after = first;
  const TuneResult r = Tune(job, *job.tuning, o);
  ClearStop();
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(r.stages.size(), 1u);
  EXPECT_TRUE(std::isfinite(r.final_cost));
  EXPECT_EQ(r.final_cost, r.stages[0].cost);
  EXPECT_EQ(r.evaluations, first);
}

// Halving with forks: every start runs in every round (4 starts, 2 rounds
// after the first), the stage ends at the least cost any of its evaluations
// found (a fork drawn away from its survivor never loses the survivor's
// best), within its budget, and the history is the same bits for 1 and 2
// threads and for one lane.
TEST(Tuner, ForkedHalvingRunsEveryStartEveryRoundAndKeepsTheBestFound) {
  Job job = SmallJob();
  StageSpec& stage = job.tuning->stages[0];
  stage.fork_spread = 0.05;
  const TuneResult one = TuneWith(job, 1);
  ASSERT_EQ(one.stages.size(), 1u);
  ASSERT_EQ(one.stages[0].starts.size(), 4u);
  for (const StartSummary& s : one.stages[0].starts) EXPECT_EQ(s.rounds, 3) << s.start;
  double least = std::numeric_limits<double>::infinity();
  for (const HistoryRow& h : one.history) least = std::min(least, h.cost);
  EXPECT_EQ(one.stages[0].cost, least);
  EXPECT_LE(one.evaluations, StageBudget(stage));
  SetLanes(1);
  const TuneResult narrow = TuneWith(job, 2);
  SetLanes(0);
  ASSERT_EQ(one.history.size(), narrow.history.size());
  for (std::size_t i = 0; i < one.history.size(); ++i) {
    ASSERT_EQ(one.history[i].z, narrow.history[i].z) << "row " << i;
    ASSERT_EQ(one.history[i].cost, narrow.history[i].cost) << "row " << i;
  }
  EXPECT_EQ(one.best.ToArray(), narrow.best.ToArray());
}

}  // namespace
}  // namespace twbmr
