#include "batch/batch_evaluator.h"

#include <omp.h>

#include <exception>

#include "batch/processes.h"
#ifdef TWBMR_MPI
#include "batch/mpi_evaluator.h"
#endif

namespace twbmr {

std::vector<double> SerialEvaluator::Map(int n, int width, const Task& task) const {
  std::vector<double> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(width));
  for (int i = 0; i < n; ++i) task(i, out.data() + static_cast<std::size_t>(i) * width);
  return out;
}

OpenMpEvaluator::OpenMpEvaluator(int threads) : threads_(threads > 0 ? threads : omp_get_max_threads()) {}

std::vector<double> OpenMpEvaluator::Map(int n, int width, const Task& task) const {
  std::vector<double> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(width));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_)
  for (int i = 0; i < n; ++i) {
    try {
      task(i, out.data() + static_cast<std::size_t>(i) * width);
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();  // never across the OpenMP region
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
}

std::unique_ptr<BatchEvaluator> MakeLocalEvaluator(int threads) {
  const int n = threads > 0 ? threads : omp_get_max_threads();
  if (n == 1) return std::make_unique<SerialEvaluator>();
  return std::make_unique<OpenMpEvaluator>(n);
}

std::unique_ptr<BatchEvaluator> MakeEvaluator(int threads) {
#ifdef TWBMR_MPI
  if (ProcessCount() > 1) return std::make_unique<MpiEvaluator>(MakeLocalEvaluator(threads));
#endif
  return MakeLocalEvaluator(threads);
}

}  // namespace twbmr
