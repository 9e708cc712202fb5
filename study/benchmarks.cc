#include "study/benchmarks.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "batch/batch_evaluator.h"
#include "batch/processes.h"
#include "core/lanes.h"
#include "io/job_selection.h"
#include "study/search_bench.h"
#include "objectives/metrics.h"
#include "identify/identifier.h"
#include "base/input_error.h"
#include "base/seeds.h"
#include "io/log_csv.h"
#include "io/job_reader.h"
#include "tuner/tuner.h"
#include "io/deployed_controller.h"
#include "verify/export_check.h"

namespace twbmr {
namespace {

// Peak resident memory of this process so far (Linux reports KiB).
double PeakMebibytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

int RunIdentifyBench(const Job& job) {
  if (!job.identify) throw InputError(job.file + ": --identify needs a job with an identify: section");
  const LogData log = ReadLog(job.identify->log, job.identify->layout);
  for (IdentifyMethod method : {IdentifyMethod::kEquationError, IdentifyMethod::kMultipleShooting}) {
    IdentifySpec spec = *job.identify;
    spec.method = method;
    const auto start = std::chrono::steady_clock::now();
    const IdentifyResult r = Identify(job.plant, spec, log);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const char* name = method == IdentifyMethod::kEquationError ? "equation_error" : "multiple_shooting";
    std::cout << fmt::format("{}_seconds: {:.3f}\n{}_iterations: {}\n", name, seconds, name, r.iterations);
  }
  std::cout << fmt::format("samples: {}\npeak_memory_mib: {:.1f}\n", log.size(), PeakMebibytes());
  return 0;
}

int RunTuneBench(const Job& job) {
  if (!job.tuning || !job.gains) throw InputError(job.file + ": --tune needs a job with gains and a tuning: section");
  double seconds[2] = {0, 0};
  TuneResult result[2];
  for (int threads = 1; threads <= 2; ++threads) {
    TuneOptions o;
    o.threads = threads;
    o.seed = job.tuning->seed;
    o.progress = false;
    const auto start = std::chrono::steady_clock::now();
    result[threads - 1] = Tune(job, *job.tuning, o);
    seconds[threads - 1] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << fmt::format("threads_{}_seconds: {:.3f}\nthreads_{}_evaluations_per_second: {:.0f}\n", threads,
                             seconds[threads - 1], threads, result[threads - 1].evaluations / seconds[threads - 1]);
  }
  std::cout << fmt::format("evaluations: {}\nspeedup_2_over_1: {:.3f}\nidentical_gains: {}\n", result[0].evaluations,
                           seconds[0] / seconds[1], result[0].best.ToArray() == result[1].best.ToArray() ? "yes" : "no");
  std::cout << fmt::format("peak_memory_mib: {:.1f}\n", PeakMebibytes());
  return 0;
}

// The cost of a batch itself: tasks that only write their index, so that the
// time is the evaluator's (in an MPI job, the claims and the exchange).
int RunBatchBench(const BenchSpec& o) {
  const std::unique_ptr<BatchEvaluator> evaluator = MakeEvaluator(1);
  constexpr int kWidth = 5;  // a cost's doubles (batch/cost_batch.cc)
  const auto task = [](int i, double* out) { std::fill(out, out + kWidth, static_cast<double>(i)); };
  for (int i = 0; i < 100; ++i) evaluator->Map(o.batch_size, kWidth, task);  // warm-up
  std::vector<double> us;
  for (int i = 0; i < o.batches; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<double> r = evaluator->Map(o.batch_size, kWidth, task);
    us.push_back(1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r[static_cast<std::size_t>(kWidth) * (o.batch_size - 1)] != o.batch_size - 1) throw std::logic_error("batch out of order");
  }
  std::sort(us.begin(), us.end());
  if (!IsRootProcess()) return 0;
  std::cout << fmt::format("evaluator: {}\nranks: {}\nbatch_tasks: {}\nbatch_bytes: {}\nbatches: {}\n", evaluator->name(),
                           ProcessCount(), o.batch_size, o.batch_size * kWidth * sizeof(double), o.batches);
  std::cout << fmt::format("us_per_batch_median: {:.2f}\nus_per_batch_p90: {:.2f}\n", us[us.size() / 2], us[us.size() * 9 / 10]);
  return 0;
}

// The exported C controller's step, in double and float, compiled with -O2
// in strict C99, timed over repeated replays of every scenario of its job.
int RunExportBench(const BenchSpec& o) {
  Job job;
  const DeployedController c = DeployGainFile(o.export_gains, "", "", "", &job);
  constexpr int kRepeats = 20;
  for (const CPrecision precision : {CPrecision::kDouble, CPrecision::kFloat}) {
    const ExportCheck check = CheckCController(c, job, "bench_node", precision, StrictC99(o.cc), kRepeats);
    if (!check.problem.empty()) throw InputError("bench --export: " + check.problem);
    long long rows = 0;
    for (const ScenarioReplay& s : check.scenarios) rows += s.rows;
    std::cout << fmt::format("{0}_steps: {1}\n{0}_ns_per_step: {2:.1f}\n{0}_max_torque_difference_Nm: {3:.3e}\n",
                             CRealType(precision), rows * kRepeats, 1e9 * check.seconds_per_step, check.MaxDifference());
  }
  return 0;
}

}  // namespace

int RunBench(const BenchSpec& o) {
  if (!o.export_gains.empty()) return RunExportBench(o);
  if (o.batches > 0) return RunBatchBench(o);
  if (ProcessCount() > 1) throw InputError("bench: under MPI only --batches runs (the others time one process)");
  if (!o.search.empty()) return RunSearchBench(o.search, o.out, o.threads, false, o.problems, o.strategies);
  Job job = LoadJob(o.job);
  if (o.tune) return RunTuneBench(job);
  if (o.identify) return RunIdentifyBench(job);
  const Gains gains = ResolveGains(&job, o.gains);
  const Scenario& sc = SelectScenario(job, o.scenario);
  // The runs differ in their sensors' seeds, as the plant samples of a
  // robust cost do, and are run Lanes() at a time with their metrics.
  std::vector<Scenario> runs(static_cast<std::size_t>(o.repeat), sc);
  for (int i = 0; i < o.repeat; ++i) runs[static_cast<std::size_t>(i)].sensors.seed = NoiseSeed(sc.sensors.seed, Stream::kTuning, i);
  std::vector<LaneRun> lanes;
  for (const Scenario& run : runs) lanes.push_back({&run, &gains});
  long long samples = 0;
  double checksum = 0;  // keeps the work observable to the optimiser
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RunMetrics> metrics = EvaluateInLanes(job.plant, lanes, Bands{});
  for (const RunMetrics& m : metrics) {
    samples += std::lround(m.t_end / sc.controller.Ts) + 1;
    checksum += m.effort;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("scenario: {}\nlanes: {}\ninstruction_set: {}\nruns: {}\n", sc.name, Lanes(),
                           LaneInstructionSet(), o.repeat);
  std::cout << fmt::format("samples: {}\nseconds: {:.4f}\n", samples, seconds);
  std::cout << fmt::format("ms_per_run: {:.4f}\n", 1e3 * seconds / o.repeat);
  std::cout << fmt::format("steps_per_second: {:.0f}\n", samples / seconds);
  std::cout << fmt::format("peak_memory_mib: {:.1f}\n", PeakMebibytes());
  std::cerr << fmt::format("(checksum {:.6g})\n", checksum);
  return 0;
}

}  // namespace twbmr
