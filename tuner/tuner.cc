#include "tuner/tuner.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <map>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <mutex>

#include <fmt/format.h>

#include <memory>
#include <thread>

#include "base/input_error.h"
#include "base/interrupt.h"
#include "base/progress.h"
#include "base/seeds.h"
#include "base/statistics.h"
#include "batch/cost_batch.h"
#include "batch/processes.h"
#include "core/random.h"
#include "io/job_reader.h"
#include "tuner/cost_broker.h"
#include "tuner/nlopt_search.h"
#include "tuner/pagmo_search.h"
#include "tuner/screening.h"
#include "tuner/stage_steps.h"

namespace twbmr {
namespace {

void CheckOptimizer(const OptimizerSpec& o, const SearchSpace& space) {
  if (IsPagmoAlgorithm(o.algorithm)) return CheckPagmoOptimizer(o, space);
  if (IsNloptAlgorithm(o.algorithm)) return CheckNloptOptimizer(o, space);
  throw InputError(fmt::format("{}: unknown algorithm '{}' (NLopt's: e.g. GN_CRS2_LM, GN_DIRECT_L, GN_ISRES, LN_SBPLX, "
                               "LN_BOBYQA, LN_NELDERMEAD; pagmo's: cmaes, xnes, sade, de1220, pso_gen)",
                               o.where, o.algorithm));
}

}  // namespace

GainSet WithHolds(GainSet set, const std::vector<GainHold>& hold) {
  std::array<double, kNumGains> g = set.gains.ToArray();
  for (const GainHold& h : hold) g[static_cast<std::size_t>(h.gain_index)] = h.value;
  set.gains = Gains::FromArray(g);
  return set;
}

namespace {
std::vector<double> StartCosts(const StageResult& s) {
  std::vector<double> c;
  for (const StartSummary& x : s.starts) c.push_back(x.best_cost);
  std::sort(c.begin(), c.end());
  return c;
}
}  // namespace

double StageResult::SpreadBest() const { return starts.empty() ? cost : StartCosts(*this).front(); }
double StageResult::SpreadWorst() const { return starts.empty() ? cost : StartCosts(*this).back(); }
double StageResult::SpreadMedian() const { return starts.empty() ? cost : Median(StartCosts(*this)); }

long StageBudget(const StageSpec& stage) {
  long per_start = 0;
  for (const OptimizerSpec& o : stage.optimizers) per_start += o.max_evals;
  return stage.screen + per_start * stage.starts;
}

GainSet JobGainSet(const Job& job) {
  return {*job.gains, job.controller.boundary_layer, job.controller.eps, job.controller.lowpass};
}

void CheckTuning(const Job& job, const TuningSpec& spec) {
  for (const StageSpec& stage : spec.stages) {
    const SearchSpace space(stage.free, JobGainSet(job));
    for (const OptimizerSpec& o : stage.optimizers) CheckOptimizer(o, space);
  }
}

namespace {

// One tuning's run: the stages in turn, each screened, searched from its
// starts and reduced to its best set, which the next stage starts from.
class TuneRun {
 public:
  TuneRun(const Job& job, const TuningSpec& spec, const TuneOptions& options)
      : job_(job),
        spec_(spec),
        options_(options),
        replay_(GroupReplay(options.replay)),
        // Every rank of an MPI job takes part in each batch and in each
        // decision to stop, unless this tuning is this rank's alone.
        shared_(ProcessCount() > 1 && !options.in_this_process),
        evaluator_(shared_ ? MakeEvaluator(options.threads) : MakeLocalEvaluator(options.threads)),
        current_(JobGainSet(job)) {
    out_.start = *job.gains;
  }

  TuneResult Run() {
    for (std::size_t si = 0; si < spec_.stages.size() && !out_.interrupted; ++si) {
      if (!RunStage(static_cast<int>(si))) break;
    }
    out_.best = current_.gains;
    out_.best_set = current_;
    out_.options_tuned = options_tuned_;
    return std::move(out_);
  }

 private:
  bool Stopped() const { return shared_ ? AgreeStop() : Interrupted(); }

  // Counts a batch's costs on the progress line and towards --stop-after.
  void Count(const std::vector<Evaluation>& costs, ProgressLine* progress) {
    const std::lock_guard<std::mutex> lock(counting_);
    for (const Evaluation& e : costs) progress->Count(e.cost);
    if (options_.on_batch) options_.on_batch(costs);
    evaluated_ += static_cast<long>(costs.size());
    if (options_.stop_after > 0 && evaluated_ >= options_.stop_after) RequestStop();
  }

  // Screens, searches and reduces stage si; false when the run stopped
  // before the stage evaluated anything (the last stage's result stands).
  bool RunStage(int si) {
    const StageSpec& stage = spec_.stages[static_cast<std::size_t>(si)];
    const Objective objective(job_.plant, stage.cost, ResolveScenarios(job_, stage.cost));
    current_ = WithHolds(current_, stage.hold);
    const SearchSpace space(stage.free, current_, options_tuned_);
    ProgressLine progress(options_.progress && IsRootProcess(),
                          fmt::format("stage {}/{} {}", si + 1, spec_.stages.size(), stage.name), "evaluations",
                          StageBudget(stage));
    // A batch's costs by `by`, counted on the progress line.
    const auto counted = [&](const BatchEvaluator& by) -> CostBroker::EvaluateBatch {
      return [&, by = &by](const std::vector<CostRequest>& batch) {
        std::vector<Evaluation> costs = EvaluateCosts(*by, objective, batch);
        Count(costs, &progress);
        return costs;
      };
    };
    const CostBroker::EvaluateBatch evaluate = counted(*evaluator_);
    // In this process (one thread or more), searchers are served as soon as
    // a worker is free, each worker's batch a vector's lanes of candidates
    // (over plant samples one candidate fills them); the benchmark's
    // convergence curves and a run over ranks need the lockstep order.
    const SerialEvaluator serial;
    CostBroker::AsReady as_ready;
    if (!shared_ && !options_.on_batch && !options_.lockstep) {
      as_ready.workers = evaluator_->workers();
      as_ready.batch_points = objective.OverSamples() ? 1 : Lanes();
      as_ready.evaluate = counted(serial);
    }
    const std::function<bool()> stopped = [this] { return Stopped(); };

    const std::vector<std::vector<double>> design =
        ScreeningDesign(space, space.FromGainSet(current_), stage.screen, stage.start_spread);
    const std::size_t screen_rows = out_.history.size();
    const std::vector<double> screened =
        Screen(design, space, si, ReplayOf(replay_, si, -1), evaluate, options_.on_record, stopped, &out_);
    std::vector<StartResult> starts;
    const bool screened_all = screened.size() == design.size() && !Stopped();
    if (screened_all) {
      starts = SearchFrom(stage, space, StartPoints(stage, space, current_, options_.seed, si, design, screened),
                          options_.seed, si, replay_, evaluate, as_ready,
                          &options_.on_record, stopped);
    }
    progress.Finish();
    out_.interrupted = !screened_all || Stopped();
    return Reduce(stage, space, screen_rows, std::move(starts));
  }

  // The stage's result from its starts (in start order: ties go to the lower
  // index), or from its screening when a stop came before any start.
  bool Reduce(const StageSpec& stage, const SearchSpace& space, std::size_t screen_rows, std::vector<StartResult> starts) {
    StageResult sr;
    sr.name = stage.name;
    sr.evaluations = static_cast<int>(out_.history.size() - screen_rows);
    std::size_t best = 0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (starts[i].best_cost < starts[best].best_cost) best = i;
      sr.starts.push_back({static_cast<int>(i), static_cast<int>(starts[i].history.size()), starts[i].best_cost,
                           starts[i].rounds});
      sr.evaluations += static_cast<int>(starts[i].history.size());
      out_.replayed += starts[i].replayed;
      out_.history.insert(out_.history.end(), starts[i].history.begin(), starts[i].history.end());
      out_.interrupted = out_.interrupted || starts[i].interrupted;
    }
    out_.evaluations += sr.evaluations;
    // Stopped before this stage evaluated anything: the result is the last
    // stage's (its finite cost), not an empty stage's.
    if (out_.interrupted && sr.evaluations == 0 && !out_.stages.empty()) return false;
    if (starts.empty()) starts.push_back(BestScreened(screen_rows));
    sr.best_start = static_cast<int>(best);
    sr.cost = starts[best].best_cost;
    sr.terminations = starts[best].terminations;
    if (std::isfinite(sr.cost)) current_ = space.ToGainSet(starts[best].z_best.data());
    options_tuned_ = space.AppliesOptions();
    out_.final_cost = sr.cost;
    // From the runs' outcomes: no cost threshold holds once weights vary.
    out_.stabilising = starts[best].best_stays_up;
    out_.stages.push_back(sr);
    return true;
  }

  // Stopped while screening: the best screened point stands for the stage.
  StartResult BestScreened(std::size_t screen_rows) const {
    StartResult s;
    for (std::size_t i = screen_rows; i < out_.history.size(); ++i) {
      if (out_.history[i].cost < s.best_cost) {
        s.best_cost = out_.history[i].cost;
        s.z_best = out_.history[i].z;
        s.best_stays_up = out_.history[i].stays_up;
      }
    }
    s.terminations = {"FORCED_STOP"};
    return s;
  }

  const Job& job_;
  const TuningSpec& spec_;
  const TuneOptions& options_;
  const Replay replay_;
  const bool shared_;
  const std::unique_ptr<BatchEvaluator> evaluator_;
  std::mutex counting_;
  long evaluated_ = 0;
  TuneResult out_;
  GainSet current_;
  bool options_tuned_ = false;
};

}  // namespace

TuneResult Tune(const Job& job, const TuningSpec& spec, const TuneOptions& options) {
  if (!options.checked) CheckTuning(job, spec);
  return TuneRun(job, spec, options).Run();
}

}  // namespace twbmr
