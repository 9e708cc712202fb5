#include "batch/batch_evaluator.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "batch/cost_batch.h"
#include "io/job_reader.h"

namespace twbmr {
namespace {

// Tasks of uneven length (as sets that fall early and sets that run to the
// end are), so that a dynamic schedule finishes them out of order.
void Task(int i, double* out) {
  double x = i;
  for (int k = 0; k < (i % 7) * 20000; ++k) x = std::sin(x) + 1.0;
  out[0] = i;
  out[1] = x;
}

TEST(BatchEvaluator, ResultsComeBackInInputOrderWhateverTheWorkers) {
  std::vector<double> expected(2 * 301);
  for (int i = 0; i < 301; ++i) Task(i, &expected[2 * static_cast<std::size_t>(i)]);
  EXPECT_EQ(SerialEvaluator().Map(301, 2, Task), expected);
  for (int threads : {1, 2, 3, 8}) EXPECT_EQ(OpenMpEvaluator(threads).Map(301, 2, Task), expected) << threads;
  EXPECT_EQ(MakeEvaluator(1)->name(), "serial");
  EXPECT_EQ(MakeEvaluator(2)->workers(), 2);
}

TEST(BatchEvaluator, RethrowsTheLowestFailingTaskAfterAllEnded) {
  std::vector<int> ran(50, 0);
  const auto task = [&](int i, double*) {
    ran[static_cast<std::size_t>(i)] = 1;
    if (i == 17 || i == 31) throw std::runtime_error("task " + std::to_string(i));
  };
  try {
    OpenMpEvaluator(3).Map(50, 1, task);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 17");
  }
  for (int r : ran) EXPECT_EQ(r, 1);
}

TEST(CostBatch, EvaluatesEachCandidateAsTheObjectiveDoesAlone) {
  const Job job = LoadJob(std::string(TWBMR_SOURCE_DIR) + "/tests/data/tune_small.yaml");
  const StageSpec& stage = job.tuning->stages[0];
  const Objective objective(job.plant, stage.cost, ResolveScenarios(job, stage.cost));
  std::vector<CostRequest> batch;
  for (double k2 : {0.1, 0.5, 1.04, 3.0, 10.0, 40.0}) {
    CostRequest r;
    r.set.gains = *job.gains;
    r.set.gains.k2 = k2;
    batch.push_back(r);
  }
  batch[2].bound = 1e-3;  // pruned: a lower bound above 1e-3
  const std::vector<Evaluation> got = EvaluateCosts(OpenMpEvaluator(2), objective, batch);
  ASSERT_EQ(got.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const Evaluation alone = objective.Evaluate(batch[i].set.gains, batch[i].bound);
    EXPECT_EQ(got[i].cost, alone.cost) << i;
    EXPECT_EQ(got[i].Describe(), alone.Describe()) << i;
  }
  EXPECT_TRUE(got[2].pruned);
  EXPECT_GT(got[2].cost, 1e-3);
}

// One or two candidates over the six weighted scenarios of the paper job's
// robust_polish stage: each scenario is a task of its own, and the
// evaluations rebuilt from their traces are Objective::Evaluate's, bit for
// bit, whether the candidate completes, falls in one scenario (on a pruning
// check row or not), or is pruned at any point of any scenario.
TEST(CostBatch, ScenariosSpreadOverWorkersGiveTheSequentialEvaluationExactly) {
  const Job job = LoadJob(std::string(TWBMR_SOURCE_DIR) + "/configs/paper.yaml");
  const StageSpec& stage = job.tuning->stages.back();
  const Objective objective(job.plant, stage.cost, ResolveScenarios(job, stage.cost));
  ASSERT_EQ(objective.scenarios().size(), 6u);
  ASSERT_TRUE(SplitsScenarios(objective, 1, 2));
  ASSERT_FALSE(SplitsScenarios(objective, 4, 2));  // enough candidates: one task each
  const double full = objective.Evaluate(*job.gains).cost;
  int pruned = 0, failed = 0, completed = 0;
  for (double k2 : {0.05, 1.04, 30.0, 400.0}) {
    for (double c3 : {0.2, 3.4, 40.0}) {
      // Bounds that prune in the first, a middle and the last scenario, and none.
      for (double bound : {1.0, 0.3 * full, 0.9 * full, 1.2 * full, std::numeric_limits<double>::infinity()}) {
        CostRequest r;
        r.set.gains = *job.gains;
        r.set.gains.k2 = k2;
        r.set.gains.c3 = c3;
        r.bound = bound;
        const Evaluation got = EvaluateCosts(OpenMpEvaluator(2), objective, {r}).front();
        const Evaluation alone = objective.Evaluate(r.set.gains, bound);
        EXPECT_EQ(got.cost, alone.cost) << k2 << " " << c3 << " " << bound;
        EXPECT_EQ(got.pruned, alone.pruned);
        EXPECT_EQ(got.Describe(), alone.Describe());
        pruned += alone.pruned;
        failed += !alone.pruned && alone.worst != Outcome::kCompleted;
        completed += !alone.pruned && alone.worst == Outcome::kCompleted;
      }
    }
  }
  // The cases above cover each way an evaluation ends.
  EXPECT_GT(pruned, 0);
  EXPECT_GT(failed, 0);
  EXPECT_GT(completed, 0);
}

}  // namespace
}  // namespace twbmr
