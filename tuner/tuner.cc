#include "tuner/tuner.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <mutex>

#include <fmt/format.h>

#include "base/interrupt.h"
#include "io/job_reader.h"
#include "core/random.h"

namespace twbmr {
namespace {

std::vector<double> UnitPoint(unsigned long seed, int stage, int start, int n) {
  SplitMix64 rng(seed * 1000003ull + static_cast<std::uint64_t>(stage) * 1009ull + static_cast<std::uint64_t>(start));
  std::vector<double> u(static_cast<std::size_t>(n));
  for (double& x : u) x = rng.Uniform();
  return u;
}

// Progress on stderr, at most twice a second, from whichever thread.
class Progress {
 public:
  Progress(bool enabled, std::string stage, long budget)
      : enabled_(enabled), stage_(std::move(stage)), budget_(budget), t0_(std::chrono::steady_clock::now()) {}

  void Count(double cost) {
    const long done = ++done_;
    if (!enabled_) return;
    std::unique_lock<std::mutex> lock(mu_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    if (cost < best_) best_ = cost;
    const double t = Elapsed();
    if (t - last_print_ < 0.5) return;
    last_print_ = t;
    const double eta = done > 0 ? t * (static_cast<double>(budget_) / done - 1.0) : 0.0;
    std::cerr << fmt::format("\r{}: {}/{} evaluations, best {:.6g}, {:.1f} s elapsed, ETA {:.0f} s   ", stage_, done,
                             budget_, best_, t, std::max(0.0, eta))
              << std::flush;
  }
  void Finish() {
    if (enabled_) std::cerr << fmt::format("\r{}: {} evaluations in {:.1f} s{:30}\n", stage_, done_.load(), Elapsed(), "");
  }

 private:
  double Elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  bool enabled_;
  std::string stage_;
  long budget_;
  std::chrono::steady_clock::time_point t0_;
  std::atomic<long> done_{0};
  std::mutex mu_;
  double best_ = std::numeric_limits<double>::infinity();
  double last_print_ = -1;
};

// The replayed rows of each (stage, start), in evaluation order.
std::map<std::pair<int, int>, std::vector<HistoryRow>> GroupReplay(const std::vector<HistoryRow>& rows) {
  std::map<std::pair<int, int>, std::vector<HistoryRow>> by_start;
  for (const HistoryRow& r : rows) by_start[{r.stage, r.start}].push_back(r);
  for (auto& [key, list] : by_start) {
    std::sort(list.begin(), list.end(), [](const HistoryRow& a, const HistoryRow& b) { return a.evaluation < b.evaluation; });
  }
  return by_start;
}

}  // namespace

GainSet JobGainSet(const Job& job) { return {*job.gains, job.controller.boundary_layer, job.controller.eps}; }

void CheckTuning(const Job& job, const TuningSpec& spec) {
  for (const StageSpec& stage : spec.stages) {
    const SearchSpace space(stage.free, JobGainSet(job));
    for (const OptimizerSpec& o : stage.optimizers) CheckOptimizer(o, space);
  }
}

TuneResult Tune(const Job& job, const TuningSpec& spec, const TuneOptions& options) {
  CheckTuning(job, spec);
  TuneResult out;
  const auto replay = GroupReplay(options.replay);
  std::atomic<long> evaluated{0};
  out.start = *job.gains;
  GainSet current = JobGainSet(job);
  bool options_tuned = false;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  for (std::size_t si = 0; si < spec.stages.size() && !out.interrupted; ++si) {
    const StageSpec& stage = spec.stages[si];
    const Objective objective(job.plant, stage.cost, ResolveScenarios(job, stage.cost));
    const SearchSpace space(stage.free, current, options_tuned);
    long budget = 0;
    for (const OptimizerSpec& o : stage.optimizers) budget += o.max_evals;
    Progress progress(options.progress, fmt::format("stage {}/{} {}", si + 1, spec.stages.size(), stage.name),
                      budget * stage.starts);
    const auto count = [&](double cost) {
      progress.Count(cost);
      if (options.stop_after > 0 && ++evaluated >= options.stop_after) RequestStop();
    };

    std::vector<StartResult> starts(static_cast<std::size_t>(stage.starts));
    std::vector<std::exception_ptr> errors(starts.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int i = 0; i < stage.starts; ++i) {
      try {
        const std::vector<double> centre = space.FromGainSet(current);
        const std::vector<double> u = UnitPoint(options.seed, static_cast<int>(si), i, space.dimension());
        const std::vector<double> z0 = i == 0                     ? centre
                                       : stage.start_spread >= 1 ? space.FromUnit(u)
                                                                 : space.Around(centre, u, stage.start_spread);
        const auto found = replay.find({static_cast<int>(si), i});
        starts[i] = RunStart(objective, space, stage.optimizers, z0, options.seed * 131 + si * 17 + i,
                             static_cast<int>(si), i, count, found == replay.end() ? nullptr : &found->second);
      } catch (...) {
        errors[i] = std::current_exception();  // never across the OpenMP region
      }
    }
    progress.Finish();
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
    // Reduce in start order: ties go to the lower index.
    StageResult sr;
    sr.name = stage.name;
    std::size_t best = 0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (starts[i].best_cost < starts[best].best_cost) best = i;
      sr.evaluations += static_cast<int>(starts[i].history.size());
      out.replayed += starts[i].replayed;
      out.history.insert(out.history.end(), starts[i].history.begin(), starts[i].history.end());
      out.interrupted = out.interrupted || starts[i].interrupted;
    }
    sr.best_start = static_cast<int>(best);
    sr.cost = starts[best].best_cost;
    sr.terminations = starts[best].terminations;
    out.evaluations += sr.evaluations;
    if (std::isfinite(sr.cost)) current = space.ToGainSet(starts[best].z_best.data());
    options_tuned = space.AppliesOptions();
    out.final_cost = sr.cost;
    // From the runs' outcomes: no cost threshold holds once weights vary.
    out.stabilising = starts[best].best_stays_up;
    out.stages.push_back(sr);
  }
  out.best = current.gains;
  out.best_set = current;
  out.options_tuned = options_tuned;
  return out;
}

}  // namespace twbmr
