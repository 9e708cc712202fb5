#include "batch/batch_evaluator.h"

#include <cmath>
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

}  // namespace
}  // namespace twbmr
