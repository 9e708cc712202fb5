#include "tuner/stage_steps.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>

#include "base/interrupt.h"
#include "core/random.h"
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

}  // namespace


// The replayed rows of each (stage, start), in evaluation order.
Replay GroupReplay(const std::vector<HistoryRow>& rows) {
  Replay by_start;
  for (const HistoryRow& r : rows) by_start[{r.stage, r.start}].push_back(r);
  for (auto& [key, list] : by_start) {
    std::sort(list.begin(), list.end(), [](const HistoryRow& a, const HistoryRow& b) { return a.evaluation < b.evaluation; });
  }
  return by_start;
}

const std::vector<HistoryRow>* ReplayOf(const Replay& replay, int stage,
                                        int start) {
  const auto found = replay.find({stage, start});
  return found == replay.end() ? nullptr : &found->second;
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
                                    const Replay& replay,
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


}  // namespace twbmr
