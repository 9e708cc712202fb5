// The MPI batch evaluator, run by ctest as `mpiexec -np 2` of this binary:
// every rank gets every result in input order, whichever rank claimed which
// task; a task's failure on one rank ends the batch on both; a stop asked on
// one rank is every rank's.
#include "batch/mpi_evaluator.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "base/interrupt.h"
#include "batch/processes.h"

namespace twbmr {
namespace {

// Uneven tasks, longer on rank 0's early claims, so that the claims differ
// from a fixed split.
void Task(int i, double* out) {
  double x = i;
  for (int k = 0; k < ((i * 7919) % 11) * 30000; ++k) x = std::sin(x) + 1.0;
  out[0] = i;
  out[1] = x;
  out[2] = -i;
}

TEST(MpiEvaluator, EveryRankGetsEveryResultInInputOrder) {
  ASSERT_EQ(ProcessCount(), 2) << "run under mpiexec -np 2";
  std::vector<double> expected(3 * 301);
  for (int i = 0; i < 301; ++i) Task(i, &expected[3 * static_cast<std::size_t>(i)]);
  const std::unique_ptr<BatchEvaluator> evaluator = MakeEvaluator(1);
  EXPECT_EQ(evaluator->name(), "mpi");
  EXPECT_EQ(evaluator->workers(), 2);
  for (int n : {301, 1, 2, 3}) {
    const std::vector<double> got = evaluator->Map(n, 3, Task);
    EXPECT_EQ(got, std::vector<double>(expected.begin(), expected.begin() + 3 * n)) << n;
  }
  EXPECT_TRUE(evaluator->Map(0, 3, Task).empty());
}

TEST(MpiEvaluator, ATaskThatFailsOnOneRankEndsTheBatchOnBoth) {
  const std::unique_ptr<BatchEvaluator> evaluator = MakeEvaluator(1);
  // Task 0 is claimed first by one of the ranks; only that rank's own
  // exception says "task 0".
  const auto task = [](int i, double* out) {
    if (i == 0) throw std::runtime_error("task 0");
    out[0] = i;
  };
  try {
    evaluator->Map(40, 1, task);
    FAIL() << "no exception on rank " << ProcessRank();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what == "task 0" || what.find("failed on rank") != std::string::npos) << what;
  }
  // The next batch runs normally.
  EXPECT_EQ(evaluator->Map(4, 1, [](int i, double* out) { out[0] = 2 * i; }), (std::vector<double>{0, 2, 4, 6}));
}

TEST(MpiEvaluator, AStopAskedOnOneRankIsAgreedByBoth) {
  ClearStop();
  EXPECT_FALSE(AgreeStop());
  if (ProcessRank() == 1) RequestStop();
  EXPECT_TRUE(AgreeStop());
  EXPECT_TRUE(Interrupted());  // raised on rank 0 too
  ClearStop();
}

TEST(MpiEvaluator, GathersEachRanksDoublesInRankOrder) {
  const std::vector<double> mine(static_cast<std::size_t>(ProcessRank()) + 1, 10.0 * ProcessRank());
  EXPECT_EQ(AllGatherDoubles(mine), (std::vector<double>{0, 10, 10}));
}

}  // namespace
}  // namespace twbmr

int main(int argc, char** argv) {
  const twbmr::ProcessSession processes(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
