// The batch evaluator of an MPI job. Every rank holds the same batch (each
// runs the same search, see batch/processes.h). The ranks claim the tasks
// from a shared counter on rank 0 (an MPI atomic, which needs nothing of rank
// 0 while it computes), as many at a time as they have threads, until none
// is left; then every rank gathers every result, in input order. Tasks
// differ in length (a set that falls ends its runs early): claiming them as
// ranks come free keeps every rank busy where a fixed split would leave
// ranks waiting for the slowest share. Which rank evaluated a task does not
// change its result: tasks are pure functions of their index.
#pragma once

#include <memory>

#include "batch/batch_evaluator.h"

namespace twbmr {

class MpiEvaluator final : public BatchEvaluator {
 public:
  // inner: this rank's evaluator (its OpenMP threads). A collective (the
  // ranks add up their workers).
  explicit MpiEvaluator(std::unique_ptr<BatchEvaluator> inner);
  // A collective: every rank calls it with the same n, width and tasks. A
  // task's exception ends the batch on every rank (rethrown on its own).
  std::vector<double> Map(int n, int width, const Task& task) const override;
  int workers() const override;
  std::string name() const override { return "mpi"; }

 private:
  std::unique_ptr<BatchEvaluator> inner_;
  int workers_ = 0;  // of every rank
};

}  // namespace twbmr
