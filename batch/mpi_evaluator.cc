#include "batch/mpi_evaluator.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <exception>
#include <stdexcept>

#include <mpi.h>

#include "base/interrupt.h"
#include "batch/processes.h"

namespace twbmr {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int CheckedCount(std::size_t doubles) {
  if (doubles > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error("a batch's results exceed what one MPI message holds (2^31 doubles); use fewer samples per run");
  }
  return static_cast<int>(doubles);
}

}  // namespace

MpiEvaluator::MpiEvaluator(std::unique_ptr<BatchEvaluator> inner) : inner_(std::move(inner)) {
  const int mine = inner_->workers();
  MPI_Allreduce(&mine, &workers_, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
}

int MpiEvaluator::workers() const { return workers_; }

std::vector<double> MpiEvaluator::Map(int n, int width, const Task& task) const {
  if (width <= 0) throw std::logic_error("MpiEvaluator::Map: results must be returned, not written in place");
  // Time in MPI calls: the overhead of the batch, with the wait for the
  // slowest rank at the exchange.
  double in_mpi = 0;
  const auto timed = [&in_mpi](auto&& call) {
    const auto t0 = std::chrono::steady_clock::now();
    call();
    in_mpi += SecondsSince(t0);
  };
  timed([] { StartClaims(); });
  const int threads = inner_->workers();
  const auto claim = [&] {
    int first = 0;
    timed([&] { first = ClaimTasks(threads); });
    return first;
  };
  // This rank's claims, each as [start, count, results of the count tasks].
  std::vector<double> mine;
  std::exception_ptr error;
  bool cut = false;  // a signal cut a run here
  for (int start = claim(); start < n && !error && !cut; start = claim()) {
    const int count = std::min(threads, n - start);
    try {
      const std::vector<double> r = inner_->Map(count, width, [&](int k, double* out) { task(start + k, out); });
      mine.push_back(start);
      mine.push_back(count);
      mine.insert(mine.end(), r.begin(), r.end());
    } catch (const RunInterrupted&) {
      cut = true;
    } catch (...) {
      error = std::current_exception();
    }
  }
  // Sizes and failures (1 an error, 2 a signal), then the claims of every rank.
  const int ranks = ProcessCount();
  int head[2] = {CheckedCount(mine.size()), error ? 1 : cut ? 2 : 0};
  std::vector<int> heads(2 * static_cast<std::size_t>(ranks));
  timed([&] { MPI_Allgather(head, 2, MPI_INT, heads.data(), 2, MPI_INT, MPI_COMM_WORLD); });
  for (int r = 0; r < ranks; ++r) {
    if (heads[2 * r + 1] == 1) {
      if (error) std::rethrow_exception(error);
      throw std::runtime_error("a task of this batch failed on rank " + std::to_string(r));
    }
  }
  for (int r = 0; r < ranks; ++r) {
    if (heads[2 * r + 1] == 2) {
      // Every rank gives the batch up alike, and stops as the one cut did.
      RequestStop();
      throw RunInterrupted();
    }
  }
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  std::size_t total = 0;
  for (int r = 0; r < ranks; ++r) {
    counts[r] = heads[2 * r];
    offsets[r] = CheckedCount(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  std::vector<double> all(total);
  timed([&] {
    MPI_Allgatherv(mine.data(), head[0], MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  });
  std::vector<double> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(width));
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t start = static_cast<std::size_t>(all[at]), count = static_cast<std::size_t>(all[at + 1]);
    std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(at + 2), count * width, out.begin() + static_cast<std::ptrdiff_t>(start * width));
    at += 2 + count * width;
  }
  CountCollective(static_cast<double>(all.size() * sizeof(double)), in_mpi);
  return out;
}

}  // namespace twbmr
