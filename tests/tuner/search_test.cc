// The search machinery of a stage: pagmo's population methods, the screening
// design, and lockstep searchers evaluated through the batch evaluator.
#include <algorithm>
#include <iterator>
#include <set>

#include <limits>

#include <gtest/gtest.h>

#include "base/interrupt.h"
#include "io/job_reader.h"
#include "objectives/objective.h"
#include "tuner/screening.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

// The small job on the first 2 s of its balance: the search machinery
// these tests hold is the same on a shorter run, which costs less.
Job SmallJob() {
  Job job = LoadJob(std::string(TWBMR_SOURCE_DIR) + "/tests/data/tune_small.yaml");
  job.scenarios[0].duration = 2.0;
  return job;
}

TuneResult TuneWith(const Job& job, int threads, long stop_after = 0, std::vector<HistoryRow> replay = {},
                    bool lockstep = false) {
  TuneOptions o;
  o.lockstep = lockstep;
  o.threads = threads;
  o.seed = job.tuning->seed;
  o.progress = false;
  o.stop_after = stop_after;
  o.replay = std::move(replay);
  ClearStop();
  TuneResult r = Tune(job, *job.tuning, o);
  ClearStop();
  return r;
}

// The small job's stage searched by one pagmo method from 3 starts.
Job WithMethod(const std::string& algorithm, int max_evals, int screen = 0) {
  Job job = SmallJob();
  StageSpec& stage = job.tuning->stages[0];
  OptimizerSpec o;
  o.algorithm = algorithm;
  o.max_evals = max_evals;
  stage.optimizers = {o};
  stage.starts = 3;
  stage.screen = screen;
  // Each start its whole share: the budgets these tests count are a method's
  // own (successive halving is tested in tests/apps/search_cli_test.cc).
  stage.halving = false;
  return job;
}

double StartCost(const Job& job) {
  const StageSpec& stage = job.tuning->stages[0];
  return Objective(job.plant, stage.cost, ResolveScenarios(job, stage.cost)).Evaluate(*job.gains).cost;
}

class PagmoMethod : public testing::TestWithParam<const char*> {};

// Each method spends its budget exactly, improves on the start, reports the
// true cost of its set, and gives the same history on 1 and 3 workers.
TEST_P(PagmoMethod, SpendsItsBudgetExactlyImprovesAndIgnoresTheWorkers) {
  const Job job = WithMethod(GetParam(), 70);
  const TuneResult one = TuneWith(job, 1);
  const TuneResult three = TuneWith(job, 3);
  EXPECT_EQ(one.evaluations, 3 * 70);
  // The set it reports is the best it evaluated, and better than the start
  // by more than the noise of a stepwise settling time.
  double best_seen = std::numeric_limits<double>::infinity();
  for (const HistoryRow& row : one.history) best_seen = std::min(best_seen, row.cost);
  EXPECT_EQ(one.final_cost, best_seen);
  EXPECT_LT(one.final_cost, 0.9 * StartCost(job));
  const StageSpec& stage = job.tuning->stages[0];
  const Objective objective(job.plant, stage.cost, ResolveScenarios(job, stage.cost));
  EXPECT_EQ(objective.Evaluate(one.best).cost, one.final_cost);
  ASSERT_EQ(one.history.size(), three.history.size());
  for (std::size_t i = 0; i < one.history.size(); ++i) {
    ASSERT_EQ(one.history[i].z, three.history[i].z) << i;
    ASSERT_EQ(one.history[i].cost, three.history[i].cost) << i;
  }
  EXPECT_EQ(one.best.ToArray(), three.best.ToArray());
}

// Served in lockstep batches or as workers come free, the searchers ask for
// the same points and get the same costs: with a searcher per worker, and
// with more searchers than workers, whose points a worker gathers into lane
// batches of several searchers as they come.
TEST(Tuner, LockstepBatchesAndAsReadyServingGiveTheSameSearch) {
  Job job = WithMethod("LN_SBPLX", 50, 60);
  job.tuning->stages[0].optimizers.insert(job.tuning->stages[0].optimizers.begin(), WithMethod("cmaes", 40).tuning->stages[0].optimizers[0]);
  Job many = WithMethod("LN_SBPLX", 30, 60);
  many.tuning->stages[0].starts = 12;
  many.tuning->stages[0].halving = true;
  many.tuning->stages[0].fork_spread = 0.02;
  for (const auto& [tried, threads] : {std::pair{&job, 3}, std::pair{&many, 2}, std::pair{&many, 1}}) {
    const TuneResult ready = TuneWith(*tried, threads);
    const TuneResult lockstep = TuneWith(*tried, threads, 0, {}, true);
    ASSERT_EQ(ready.history.size(), lockstep.history.size()) << threads;
    for (std::size_t i = 0; i < ready.history.size(); ++i) {
      ASSERT_EQ(ready.history[i].z, lockstep.history[i].z) << threads << " " << i;
      ASSERT_EQ(ready.history[i].cost, lockstep.history[i].cost) << threads << " " << i;
    }
  }
  EXPECT_EQ(TuneWith(job, 3).evaluations, 60 + 3 * 90);
}

INSTANTIATE_TEST_SUITE_P(Tuner, PagmoMethod, testing::Values("cmaes", "xnes", "sade", "de1220", "pso_gen"));

TEST(Tuner, CmaesRestartsWithADoubledPopulationOnceItConverges) {
  // A large budget on a 4-gain stage: CMA-ES meets its tolerances and
  // restarts; the first second of the balance is cost enough for that.
  Job job = WithMethod("cmaes", 1500);
  job.scenarios[0].duration = 1.0;
  const TuneResult r = TuneWith(job, 2);
  EXPECT_EQ(r.evaluations, 3 * 1500);
  EXPECT_NE(r.stages[0].terminations[0].find("restarts"), std::string::npos) << r.stages[0].terminations[0];
}

TEST(Screening, DesignCoversTheLogScaledBoxAndStartsAtTheCurrentPoint) {
  const Job job = SmallJob();
  const SearchSpace space(job.tuning->stages[0].free, GainSet{*job.gains});
  const std::vector<double> current = space.FromGainSet(GainSet{*job.gains});
  const auto design = ScreeningDesign(space, current, 500);
  ASSERT_EQ(design.size(), 500u);
  EXPECT_EQ(design[0], current);
  const std::vector<double> lo = space.Lower(), hi = space.Upper();
  // Halton's points 1 and 2 in coordinate j are 1/p and 2/p for j's prime p
  // (past 2: base 2 gives 1/2, 1/4), in the unit box of the coordinates.
  const double primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41};
  ASSERT_LE(lo.size(), std::size(primes));
  for (std::size_t j = 0; j < lo.size(); ++j) {
    const double p = primes[j];
    EXPECT_NEAR((design[1][j] - lo[j]) / (hi[j] - lo[j]), 1 / p, 1e-12) << j;
    EXPECT_NEAR((design[2][j] - lo[j]) / (hi[j] - lo[j]), p == 2 ? 0.25 : 2 / p, 1e-12) << j;
  }
  for (std::size_t j = 0; j < lo.size(); ++j) {
    double mn = hi[j], mx = lo[j], below_mid = 0;
    for (std::size_t i = 1; i < design.size(); ++i) {
      mn = std::min(mn, design[i][j]);
      mx = std::max(mx, design[i][j]);
      below_mid += design[i][j] < 0.5 * (lo[j] + hi[j]) ? 1 : 0;
    }
    // Low discrepancy: near both ends, and half of the points on each side.
    EXPECT_LT(mn, lo[j] + 0.01 * (hi[j] - lo[j]));
    EXPECT_GT(mx, hi[j] - 0.01 * (hi[j] - lo[j]));
    EXPECT_NEAR(below_mid / 499.0, 0.5, 0.01);
  }
  EXPECT_EQ(BestIndices({3, 1, 2, 1, 0.5}, 3), (std::vector<int>{4, 1, 3}));
}

TEST(Tuner, ScreenedStagesStartFromTheBestScreenedPoints) {
  const Job job = WithMethod("LN_NELDERMEAD", 40, 120);
  const TuneResult r = TuneWith(job, 2);
  EXPECT_EQ(r.evaluations, 120 + 3 * 40);
  std::vector<double> screened;
  std::vector<std::vector<double>> design;
  std::map<int, std::vector<double>> first;
  for (const HistoryRow& h : r.history) {
    if (h.start < 0) {
      screened.push_back(h.cost);
      design.push_back(h.z);
    } else if (h.evaluation == 0) {
      first[h.start] = h.z;
    }
  }
  ASSERT_EQ(screened.size(), 120u);
  const std::vector<int> best = BestIndices(screened, 3);
  for (int s = 0; s < 3; ++s) EXPECT_EQ(first.at(s), design[static_cast<std::size_t>(best[s])]) << s;
  EXPECT_LE(r.final_cost, screened[static_cast<std::size_t>(best[0])]);
}

// Stopped part-way (in the screening and in the searchers), then resumed from
// the history: the same result as a run never stopped.
TEST(Tuner, AStoppedScreenedPagmoStageResumesToTheUninterruptedResult) {
  Job job = WithMethod("cmaes", 60, 90);
  OptimizerSpec polish;
  polish.algorithm = "LN_SBPLX";
  polish.max_evals = 30;
  job.tuning->stages[0].optimizers.push_back(polish);
  const TuneResult whole = TuneWith(job, 2);
  for (long stop : {40L, 200L}) {
    const TuneResult part = TuneWith(job, 2, stop);
    ASSERT_TRUE(part.interrupted) << stop;
    EXPECT_LT(part.evaluations, whole.evaluations);
    const TuneResult resumed = TuneWith(job, 1, 0, part.history);
    EXPECT_FALSE(resumed.interrupted);
    EXPECT_EQ(resumed.best.ToArray(), whole.best.ToArray()) << stop;
    EXPECT_EQ(resumed.final_cost, whole.final_cost);
    EXPECT_EQ(resumed.replayed, part.evaluations);
  }
}

}  // namespace
}  // namespace twbmr
