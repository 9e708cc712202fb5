// The one place where independent work is spread over workers: the costs of
// a search's candidates, the Monte-Carlo runs of a robustness check, the
// designs of a pole scan. A batch is n tasks, each a pure function of its
// index writing `width` doubles; the results come back in index order, so
// nothing a caller computes depends on the number of workers or on how the
// tasks were scheduled. Results are plain doubles so that an implementation
// may run tasks in other processes (MPI) and gather them.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace twbmr {

class BatchEvaluator {
 public:
  // task(i, out): the i-th result into out[0 .. width).
  using Task = std::function<void(int i, double* out)>;

  virtual ~BatchEvaluator() = default;
  // The n x width results, row i being task i's. A task's exception is
  // rethrown here (the lowest index first), after every task has ended.
  virtual std::vector<double> Map(int n, int width, const Task& task) const = 0;
  // How many tasks may run at once.
  virtual int workers() const = 0;
  virtual std::string name() const = 0;
};

// One task after another on the calling thread.
class SerialEvaluator final : public BatchEvaluator {
 public:
  std::vector<double> Map(int n, int width, const Task& task) const override;
  int workers() const override { return 1; }
  std::string name() const override { return "serial"; }
};

// OpenMP threads, dynamic scheduling one task at a time (tasks differ in
// length: a set that falls ends its runs early).
class OpenMpEvaluator final : public BatchEvaluator {
 public:
  explicit OpenMpEvaluator(int threads);
  std::vector<double> Map(int n, int width, const Task& task) const override;
  int workers() const override { return threads_; }
  std::string name() const override { return "openmp"; }

 private:
  int threads_;
};

// Serial for one thread, OpenMP otherwise; threads <= 0: OpenMP's default.
// In an MPI job of several ranks, that many threads on each rank, behind an
// MpiEvaluator.
// A collective in an MPI job: every rank makes it at the same point.
std::unique_ptr<BatchEvaluator> MakeEvaluator(int threads);
// This process's threads only, in an MPI job too (a rank's own work).
std::unique_ptr<BatchEvaluator> MakeLocalEvaluator(int threads);

}  // namespace twbmr
