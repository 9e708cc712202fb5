#include "batch/batch_evaluator.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "batch/cost_batch.h"
#include "core/lanes.h"
#include "io/job_reader.h"
#include "tests/recorded_cost.h"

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

// Costs of candidates and of plant samples are the same bits with one run
// per vector and with the machine's width, pruned or not.
TEST(CostBatch, CostsDoNotDependOnTheLaneCount) {
  for (const bool robust : {false, true}) {
    const std::string file = robust ? "over 6 plant samples" : "tune_small.yaml";
    Job job = LoadJob(std::string(TWBMR_SOURCE_DIR) + "/tests/data/tune_small.yaml");
    CostSpec cost = job.tuning->stages[0].cost;
    if (robust) {
      Uncertainty u;
      u.samples = 6;
      u.seed = 2;
      ParameterDistribution m_p;
      m_p.param = PlantParamIndex("m_p");
      m_p.kind = ParameterDistribution::Kind::kRelative;
      m_p.std_dev = 0.1;
      u.parameters.push_back(m_p);
      job.uncertainty = u;
      cost.samples = 6;
    }
    const Objective objective(job.plant, cost, ResolveScenarios(job, cost));
    ASSERT_EQ(objective.OverSamples(), robust);
    std::vector<CostRequest> batch;
    for (int i = 0; i < 11; ++i) {
      CostRequest r;
      r.set.gains = *job.gains;
      r.set.gains.k2 *= 0.2 + 0.3 * i;
      r.set.boundary_layer = 0.02 * i;
      r.apply_options = i % 2 == 1;
      r.bound = i % 3 == 0 ? 1e-3 : std::numeric_limits<double>::infinity();
      batch.push_back(r);
    }
    SetLanes(1);
    const std::vector<Evaluation> one = EvaluateCosts(OpenMpEvaluator(2), objective, batch);
    SetLanes(0);
    const std::vector<Evaluation> wide = EvaluateCosts(OpenMpEvaluator(2), objective, batch);
    ASSERT_EQ(one.size(), wide.size());
    int pruned = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(std::memcmp(&one[i].cost, &wide[i].cost, sizeof(double)), 0) << file << " " << i;
      EXPECT_EQ(one[i].Describe(), wide[i].Describe()) << file << " " << i;
      pruned += one[i].pruned ? 1 : 0;
    }
    if (!objective.OverSamples()) {
      EXPECT_GT(pruned, 0) << file;
    }
  }
}

// The paper job's polish stage, six scenarios of four time lines, cut to 2 s
// a run.
struct MultiScenario {
  Job job;
  CostSpec cost;
  std::vector<Scenario> scenarios;
};

MultiScenario PaperPolish() {
  MultiScenario m{LoadJob(std::string(TWBMR_SOURCE_DIR) + "/configs/paper.yaml"), {}, {}};
  for (Scenario& sc : m.job.scenarios) sc.duration = 2.0;
  m.cost = m.job.tuning->stages.back().cost;
  m.scenarios = ResolveScenarios(m.job, m.cost);
  return m;
}

std::vector<CostRequest> Candidates(const Gains& start, int n) {
  std::vector<CostRequest> batch;
  for (int i = 0; i < n; ++i) {
    CostRequest r;
    r.set.gains = start;
    r.set.gains.k2 *= 0.3 + 0.25 * i;
    r.set.gains.c3 *= 1.5 - 0.1 * i;
    batch.push_back(r);
  }
  return batch;
}

// A cost over several scenarios is the weighted sum of each scenario's cost,
// its metrics taken from the run's recorded rows (the row accumulator, not
// the lanes' one).
TEST(CostBatch, AMultiScenarioCostIsTheWeightedSumOfItsScenariosRecordedAlone) {
  const MultiScenario m = PaperPolish();
  ASSERT_EQ(m.scenarios.size(), 6u);
  const Objective objective(m.job.plant, m.cost, m.scenarios);
  const std::vector<CostRequest> batch = Candidates(*m.job.gains, 3);
  const std::vector<Evaluation> got = EvaluateCosts(OpenMpEvaluator(2), objective, batch);
  ASSERT_EQ(m.cost.scenario_weights.size(), 6u);  // the job's own weights, not the default
  for (std::size_t c = 0; c < batch.size(); ++c) {
    const double expected = CostFromRecordedRows(m.job.plant, m.cost, m.scenarios, batch[c].set.gains);
    EXPECT_FALSE(got[c].pruned) << c;
    EXPECT_NEAR(got[c].cost, expected, 1e-9 * expected) << c;
  }
}

// Pruned or not, the costs of a multi-scenario batch are the same bits for
// one lane and the machine's width, and for 1, 2 and 3 workers; a pruned
// cost lies above its bound and at most at the full cost.
TEST(CostBatch, MultiScenarioCostsDoNotDependOnLanesOrWorkers) {
  const MultiScenario m = PaperPolish();
  const Objective objective(m.job.plant, m.cost, m.scenarios);
  std::vector<CostRequest> batch = Candidates(*m.job.gains, 5);
  const std::vector<Evaluation> full = EvaluateCosts(SerialEvaluator(), objective, batch);
  for (std::size_t c = 0; c < batch.size(); ++c) {
    ASSERT_FALSE(full[c].pruned) << c;
    if (c % 2 == 0) batch[c].bound = 0.3 * full[c].cost;
  }
  SetLanes(1);
  const std::vector<Evaluation> one = EvaluateCosts(OpenMpEvaluator(1), objective, batch);
  SetLanes(0);
  for (int workers : {1, 2, 3}) {
    const std::vector<Evaluation> wide = EvaluateCosts(OpenMpEvaluator(workers), objective, batch);
    for (std::size_t c = 0; c < batch.size(); ++c) {
      EXPECT_EQ(std::memcmp(&one[c].cost, &wide[c].cost, sizeof(double)), 0) << workers << " " << c;
      EXPECT_EQ(one[c].Describe(), wide[c].Describe()) << workers << " " << c;
    }
  }
  for (std::size_t c = 0; c < batch.size(); ++c) {
    EXPECT_EQ(one[c].pruned, c % 2 == 0) << c;
    if (!one[c].pruned) {
      EXPECT_EQ(one[c].cost, full[c].cost) << c;
      continue;
    }
    EXPECT_GT(one[c].cost, batch[c].bound) << c;
    EXPECT_LE(one[c].cost, full[c].cost) << c;
  }
}

}  // namespace
}  // namespace twbmr
