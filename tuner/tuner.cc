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
#include "batch/cost_batch.h"
#include "batch/processes.h"
#include "core/random.h"
#include "io/job_reader.h"
#include "tuner/cost_broker.h"
#include "tuner/nlopt_search.h"
#include "tuner/pagmo_search.h"
#include "tuner/screening.h"

namespace twbmr {
namespace {

std::vector<double> UnitPoint(unsigned long seed, int stage, int start, int n) {
  SplitMix64 rng(seed * 1000003ull + static_cast<std::uint64_t>(stage) * 1009ull + static_cast<std::uint64_t>(start));
  std::vector<double> u(static_cast<std::size_t>(n));
  for (double& x : u) x = rng.Uniform();
  return u;
}

// The replayed rows of each (stage, start), in evaluation order.
std::map<std::pair<int, int>, std::vector<HistoryRow>> GroupReplay(const std::vector<HistoryRow>& rows) {
  std::map<std::pair<int, int>, std::vector<HistoryRow>> by_start;
  for (const HistoryRow& r : rows) by_start[{r.stage, r.start}].push_back(r);
  for (auto& [key, list] : by_start) {
    std::sort(list.begin(), list.end(), [](const HistoryRow& a, const HistoryRow& b) { return a.evaluation < b.evaluation; });
  }
  return by_start;
}

const std::vector<HistoryRow>* ReplayOf(const std::map<std::pair<int, int>, std::vector<HistoryRow>>& replay, int stage,
                                        int start) {
  const auto found = replay.find({stage, start});
  return found == replay.end() ? nullptr : &found->second;
}

void CheckOptimizer(const OptimizerSpec& o, const SearchSpace& space) {
  if (IsPagmoAlgorithm(o.algorithm)) return CheckPagmoOptimizer(o, space);
  if (IsNloptAlgorithm(o.algorithm)) return CheckNloptOptimizer(o, space);
  throw InputError(fmt::format("{}: unknown algorithm '{}' (NLopt's: e.g. GN_CRS2_LM, GN_DIRECT_L, GN_ISRES, LN_SBPLX, "
                               "LN_BOBYQA, LN_NELDERMEAD; pagmo's: cmaes, xnes, sade, de1220, pso_gen)",
                               o.where, o.algorithm));
}

// One start: the stage's optimizers in sequence, each from the best so far.
void RunStart(const StageSpec& stage, unsigned long seed, Searcher* searcher) {
  StartResult& r = searcher->result();
  for (std::size_t i = 0; i < stage.optimizers.size(); ++i) {
    const OptimizerSpec& o = stage.optimizers[i];
    searcher->SetBudget(searcher->Spent() + o.max_evals);
    try {
      r.terminations.push_back(IsPagmoAlgorithm(o.algorithm) ? RunPagmo(o, seed * 7919 + i, searcher)
                                                             : RunNlopt(o, seed * 7919 + i, searcher));
    } catch (const SearchStopped&) {
      r.interrupted = true;
      r.terminations.push_back("FORCED_STOP");
      return;
    }
  }
}

// Screening: the design's points in batches (the run may stop between two),
// replayed where the checkpoint has them. Returns the design's costs so far.
std::vector<double> Screen(const std::vector<std::vector<double>>& design, const SearchSpace& space, int stage,
                           const std::vector<HistoryRow>* replay, const CostBroker::EvaluateBatch& evaluate,
                           const std::function<void(const HistoryRow&)>& on_record,
                           const std::function<bool()>& stopped, TuneResult* out) {
  constexpr std::size_t kChunk = 256;
  std::vector<double> costs;
  for (std::size_t begin = 0; begin < design.size() && !stopped(); begin += kChunk) {
    const std::size_t end = std::min(design.size(), begin + kChunk);
    std::vector<CostRequest> ask;
    std::vector<std::size_t> asked;
    for (std::size_t i = begin; i < end; ++i) {
      const bool replayed = replay && i < replay->size() && (*replay)[i].z == design[i];
      if (!replayed) {
        ask.push_back({space.ToGainSet(design[i].data()), space.AppliesOptions()});
        asked.push_back(i);
      }
    }
    std::vector<Evaluation> answers;
    try {
      answers = evaluate(ask);
    } catch (const RunInterrupted&) {
      break;  // a signal cut the chunk: the screened points so far stand
    }
    std::size_t next = 0;
    for (std::size_t i = begin; i < end; ++i) {
      HistoryRow row{stage, -1, static_cast<int>(i), 0, "", design[i]};
      if (next < asked.size() && asked[next] == i) {
        row.cost = answers[next].cost;
        row.outcome = answers[next].Describe();
        row.stays_up = answers[next].StaysUp();
        ++next;
        if (on_record) on_record(row);
      } else {
        row.cost = (*replay)[i].cost;
        row.outcome = (*replay)[i].outcome;
        row.stays_up = (*replay)[i].stays_up;
        ++out->replayed;
      }
      costs.push_back(row.cost);
      out->history.push_back(std::move(row));
    }
  }
  return costs;
}

// Where each start begins: the best screened points, else the current gains
// and points drawn at random (in the box around them with start_spread < 1).
std::vector<std::vector<double>> StartPoints(const StageSpec& stage, const SearchSpace& space, const GainSet& current,
                                             unsigned long seed, int si, const std::vector<std::vector<double>>& design,
                                             const std::vector<double>& screened) {
  std::vector<std::vector<double>> z0;
  if (stage.screen > 0) {
    for (int i : BestIndices(screened, stage.starts)) z0.push_back(design[static_cast<std::size_t>(i)]);
    return z0;
  }
  const std::vector<double> centre = space.FromGainSet(current);
  for (int i = 0; i < stage.starts; ++i) {
    const std::vector<double> u = UnitPoint(seed, si, i, space.dimension());
    z0.push_back(i == 0                     ? centre
                 : stage.start_spread >= 1 ? space.FromUnit(u)
                                           : space.Around(centre, u, stage.start_spread));
  }
  return z0;
}

// The starts of a stage, one thread each, their costs served by the broker:
// direct_workers > 0: as ready by that many workers, with `direct`; else in
// lockstep batches by `evaluate` on this thread.
std::vector<StartResult> SearchFrom(const StageSpec& stage, const SearchSpace& space,
                                    const std::vector<std::vector<double>>& z0, unsigned long seed, int si,
                                    const std::map<std::pair<int, int>, std::vector<HistoryRow>>& replay,
                                    const CostBroker::EvaluateBatch& evaluate, int direct_workers,
                                    const CostBroker::EvaluateBatch& direct,
                                    const std::function<void(const HistoryRow&)>* on_record,
                                    const std::function<bool()>& stopped) {
  const int n = static_cast<int>(z0.size());
  CostBroker broker = direct_workers > 0 ? CostBroker(n, direct_workers, direct, [] { return Interrupted(); })
                                         : CostBroker(n);
  std::vector<std::unique_ptr<Searcher>> searchers;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i) {
    searchers.push_back(std::make_unique<Searcher>(&broker, i, space, si, i, ReplayOf(replay, si, i)));
    searchers.back()->result().z_best = z0[static_cast<std::size_t>(i)];
    searchers.back()->OnRecord(on_record);
  }
  for (int i = 0; i < n; ++i) {
    threads.emplace_back([&, i] {
      try {
        RunStart(stage, seed * 131 + static_cast<unsigned long>(si) * 17 + static_cast<unsigned long>(i), searchers[i].get());
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
      }
      broker.Done(i);
    });
  }
  std::exception_ptr served;
  try {
    broker.Serve(evaluate, stopped);
  } catch (...) {
    served = std::current_exception();
  }
  for (std::thread& t : threads) t.join();
  if (served) std::rethrow_exception(served);
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  std::vector<StartResult> results;
  for (auto& s : searchers) results.push_back(std::move(s->result()));
  return results;
}

}  // namespace

GainSet WithHolds(GainSet set, const std::vector<GainHold>& hold) {
  std::array<double, kNumGains> g = set.gains.ToArray();
  for (const GainHold& h : hold) g[static_cast<std::size_t>(h.gain_index)] = h.value;
  set.gains = Gains::FromArray(g);
  return set;
}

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

TuneResult Tune(const Job& job, const TuningSpec& spec, const TuneOptions& options) {
  CheckTuning(job, spec);
  TuneResult out;
  const auto replay = GroupReplay(options.replay);
  // Every rank of an MPI job takes part in each batch and in each decision to
  // stop, unless this tuning is this rank's alone.
  const bool shared = ProcessCount() > 1 && !options.in_this_process;
  const std::unique_ptr<BatchEvaluator> evaluator =
      shared ? MakeEvaluator(options.threads) : MakeLocalEvaluator(options.threads);
  const std::function<bool()> stopped = [shared] { return shared ? AgreeStop() : Interrupted(); };
  long evaluated = 0;
  out.start = *job.gains;
  GainSet current = JobGainSet(job);
  bool options_tuned = false;
  for (std::size_t si = 0; si < spec.stages.size() && !out.interrupted; ++si) {
    const StageSpec& stage = spec.stages[si];
    const int stage_index = static_cast<int>(si);
    const Objective objective(job.plant, stage.cost, ResolveScenarios(job, stage.cost));
    current = WithHolds(current, stage.hold);
    const SearchSpace space(stage.free, current, options_tuned);
    ProgressLine progress(options.progress && IsRootProcess(),
                          fmt::format("stage {}/{} {}", si + 1, spec.stages.size(), stage.name), "evaluations",
                          StageBudget(stage));
    std::mutex counting;
    const auto count = [&](const std::vector<Evaluation>& costs) {
      const std::lock_guard<std::mutex> lock(counting);
      for (const Evaluation& e : costs) progress.Count(e.cost);
      if (options.on_batch) options.on_batch(costs);
      evaluated += static_cast<long>(costs.size());
      if (options.stop_after > 0 && evaluated >= options.stop_after) RequestStop();
    };
    const CostBroker::EvaluateBatch evaluate = [&](const std::vector<CostRequest>& batch) {
      std::vector<Evaluation> costs = EvaluateCosts(*evaluator, objective, batch);
      count(costs);
      return costs;
    };
    // In this process (one thread or more), searchers are served as soon as
    // a worker is free; the benchmark's convergence curves need the lockstep
    // order instead.
    const SerialEvaluator serial;
    const CostBroker::EvaluateBatch direct = [&](const std::vector<CostRequest>& batch) {
      std::vector<Evaluation> costs = EvaluateCosts(serial, objective, batch);
      count(costs);
      return costs;
    };
    const bool as_ready = !shared && !options.on_batch && !options.lockstep;
    const int direct_workers = as_ready ? evaluator->workers() : 0;

    const std::vector<std::vector<double>> design =
        ScreeningDesign(space, space.FromGainSet(current), stage.screen,
                        options.seed * 1000003ull + static_cast<std::uint64_t>(si) * 1009ull + 0x5c7ee11ull);
    const std::size_t screen_rows = out.history.size();
    const std::vector<double> screened =
        Screen(design, space, stage_index, ReplayOf(replay, stage_index, -1), evaluate, options.on_record, stopped, &out);
    std::vector<StartResult> starts;
    const bool screened_all = screened.size() == design.size() && !stopped();
    if (screened_all) {
      starts = SearchFrom(stage, space, StartPoints(stage, space, current, options.seed, stage_index, design, screened),
                          options.seed, stage_index, replay, evaluate, direct_workers, direct, &options.on_record, stopped);
    }
    progress.Finish();
    // Reduce in start order: ties go to the lower index.
    StageResult sr;
    sr.name = stage.name;
    sr.evaluations = static_cast<int>(out.history.size() - screen_rows);
    out.interrupted = !screened_all || stopped();
    std::size_t best = 0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (starts[i].best_cost < starts[best].best_cost) best = i;
      sr.evaluations += static_cast<int>(starts[i].history.size());
      out.replayed += starts[i].replayed;
      out.history.insert(out.history.end(), starts[i].history.begin(), starts[i].history.end());
      out.interrupted = out.interrupted || starts[i].interrupted;
    }
    out.evaluations += sr.evaluations;
    // Stopped before this stage evaluated anything: the result is the last
    // stage's (its finite cost), not an empty stage's.
    if (out.interrupted && sr.evaluations == 0 && !out.stages.empty()) break;
    if (starts.empty()) {
      // Stopped while screening: the best screened point stands for the stage.
      StartResult s;
      for (std::size_t i = screen_rows; i < out.history.size(); ++i) {
        if (out.history[i].cost < s.best_cost) {
          s.best_cost = out.history[i].cost;
          s.z_best = out.history[i].z;
          s.best_stays_up = out.history[i].stays_up;
        }
      }
      s.terminations = {"FORCED_STOP"};
      starts.push_back(std::move(s));
    }
    sr.best_start = static_cast<int>(best);
    sr.cost = starts[best].best_cost;
    sr.terminations = starts[best].terminations;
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
