#include "tuner/stage_steps.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <thread>

#include "base/interrupt.h"
#include "base/seeds.h"
#include "core/random.h"
#include "tuner/nlopt_search.h"
#include "tuner/pagmo_search.h"
#include "tuner/screening.h"

namespace twbmr {
namespace {

std::vector<double> UnitPoint(std::uint64_t seed, int n) {
  SplitMix64 rng(seed);
  std::vector<double> u(static_cast<std::size_t>(n));
  for (double& x : u) x = rng.Uniform();
  return u;
}

// One start: the optimizers in sequence, each from the best so far.
void RunStart(const std::vector<OptimizerSpec>& optimizers, unsigned long seed, Searcher* searcher) {
  StartResult& r = searcher->result();
  for (std::size_t i = 0; i < optimizers.size(); ++i) {
    const OptimizerSpec& o = optimizers[i];
    searcher->SetBudget(searcher->Spent() + o.max_evals);
    try {
      r.terminations.push_back(IsPagmoAlgorithm(o.algorithm) ? RunPagmo(o, OptimizerSeed(seed, i), searcher)
                                                             : RunNlopt(o, OptimizerSeed(seed, i), searcher));
    } catch (const SearchStopped&) {
      r.interrupted = true;
      r.terminations.push_back("FORCED_STOP");
      return;
    }
  }
}

// One round of a stage's search: start ids[i] continues from from[i] with
// the optimizers, every start on a thread of its own, their costs served by
// the broker (as ready where as_ready has workers, else in lockstep).
std::vector<StartResult> SearchRound(const std::vector<std::vector<OptimizerSpec>>& optimizers, int round,
                                     const SearchSpace& space,
                                     std::vector<StartResult> from, const std::vector<int>& ids, unsigned long seed,
                                     int si, const Replay& replay, const CostBroker::EvaluateBatch& evaluate,
                                     const CostBroker::AsReady& as_ready,
                                     const std::function<void(const HistoryRow&)>* on_record,
                                     const std::function<bool()>& stopped) {
  const int n = static_cast<int>(from.size());
  CostBroker broker = as_ready.workers > 0 ? CostBroker(n, as_ready, [] { return Interrupted(); }) : CostBroker(n);
  std::vector<std::unique_ptr<Searcher>> searchers;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i) {
    const int id = ids[static_cast<std::size_t>(i)];
    searchers.push_back(std::make_unique<Searcher>(&broker, i, space, si, id, ReplayOf(replay, si, id)));
    searchers.back()->Resume(std::move(from[static_cast<std::size_t>(i)]));
    searchers.back()->OnRecord(on_record);
  }
  for (int i = 0; i < n; ++i) {
    const unsigned long start_seed = RoundSeed(seed, si, ids[static_cast<std::size_t>(i)], round);
    threads.emplace_back([&, i, start_seed] {
      try {
        ++searchers[i]->result().rounds;
        RunStart(optimizers[static_cast<std::size_t>(i)], start_seed, searchers[i].get());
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

// Successive halving goes on until this many starts are left. One: the
// deepest last round, which made the paper job's final cost the least
// dependent on its seed (docs/search.md), though it searches one point at a
// time and leaves the other lanes and cores idle.
constexpr std::size_t kFewestStarts = 1;

// Round 0 of successive halving: the optimizers on half their budgets (at
// least one evaluation each).
std::vector<OptimizerSpec> Halved(std::vector<OptimizerSpec> optimizers) {
  for (OptimizerSpec& o : optimizers) o.max_evals = std::max(1, o.max_evals / 2);
  return optimizers;
}

// `total` evaluations of `last` split over n starts, the first total % n
// with one more.
std::vector<std::vector<OptimizerSpec>> Shared(const OptimizerSpec& last, long total, std::size_t n) {
  std::vector<std::vector<OptimizerSpec>> out(n, {last});
  for (std::size_t i = 0; i < n; ++i) {
    out[i][0].max_evals = std::max(1, static_cast<int>(total / static_cast<long>(n) + (static_cast<long>(i) < total % static_cast<long>(n) ? 1 : 0)));
  }
  return out;
}

// The indices of the better `keep` of `among`, by best cost (ties: the lower index).
std::vector<int> Better(const std::vector<StartResult>& results, const std::vector<int>& among, std::size_t keep) {
  std::vector<int> order = among;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return results[static_cast<std::size_t>(a)].best_cost < results[static_cast<std::size_t>(b)].best_cost;
  });
  order.resize(std::min(keep, order.size()));
  std::sort(order.begin(), order.end());
  return order;
}

// A round of halving with forks: the better half of the lineages (by their
// searchers' best cost, the lower searcher on a tie) survive, and every
// searcher takes one up in turn: the first of a lineage from its best point
// (and cost), the others from a point drawn around it. A searcher keeps its
// own history and count.
void Fork(double spread, const SearchSpace& space, unsigned long seed, int si, int round, std::vector<int>* lineage,
          std::vector<StartResult>* results) {
  const std::size_t n = results->size();
  std::vector<int> best_of;  // per lineage still running: its best searcher, in lineage order
  for (std::size_t k = 0; k < n; ++k) {
    const int l = (*lineage)[k];
    if (static_cast<std::size_t>(l) >= best_of.size()) best_of.resize(static_cast<std::size_t>(l) + 1, -1);
    int& b = best_of[static_cast<std::size_t>(l)];
    if (b < 0 || (*results)[k].best_cost < (*results)[static_cast<std::size_t>(b)].best_cost) b = static_cast<int>(k);
  }
  std::vector<int> heads;
  for (int b : best_of) {
    if (b >= 0) heads.push_back(b);
  }
  const std::vector<int> kept = Better(*results, heads, (heads.size() + 1) / 2);
  struct Survivor {
    int lineage;
    std::vector<double> z_best;
    double best_cost;
    bool best_stays_up;
  };
  std::vector<Survivor> survivors;  // copied first: the searchers' own results are overwritten below
  for (int b : kept) {
    const StartResult& r = (*results)[static_cast<std::size_t>(b)];
    survivors.push_back({(*lineage)[static_cast<std::size_t>(b)], r.z_best, r.best_cost, r.best_stays_up});
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Survivor& s = survivors[k % survivors.size()];
    StartResult& r = (*results)[k];
    (*lineage)[k] = s.lineage;
    if (k < survivors.size()) {
      r.z_best = s.z_best;
      r.best_cost = s.best_cost;
      r.best_stays_up = s.best_stays_up;
      continue;
    }
    const std::vector<double> u = UnitPoint(ForkPointSeed(seed, si, static_cast<int>(k), round), space.dimension());
    r.z_best = space.Around(s.z_best, u, spread);
    r.best_cost = std::numeric_limits<double>::infinity();
    r.best_stays_up = false;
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
  // The workers wait at each chunk's end for its last lane batch: large
  // chunks keep them busy, and a signal still cuts one at once.
  constexpr std::size_t kChunk = 1024;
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
    const std::vector<double> u = UnitPoint(StartPointSeed(seed, si, i), space.dimension());
    z0.push_back(i == 0                     ? centre
                 : stage.start_spread >= 1 ? space.FromUnit(u)
                                           : space.Around(centre, u, stage.start_spread));
  }
  return z0;
}

// The starts of a stage, one thread each, their costs served by the broker:
// as ready where as_ready has workers, else in lockstep batches by
// `evaluate` on this thread. With halving, rounds of
// successive halving follow the first (docs/search.md).
std::vector<StartResult> SearchFrom(const StageSpec& stage, const SearchSpace& space,
                                    const std::vector<std::vector<double>>& z0, unsigned long seed, int si,
                                    const Replay& replay,
                                    const CostBroker::EvaluateBatch& evaluate,
                                    const CostBroker::AsReady& as_ready,
                                    const std::function<void(const HistoryRow&)>* on_record,
                                    const std::function<bool()>& stopped) {
  const std::size_t n = z0.size();
  std::vector<StartResult> results(n);
  std::vector<int> alive(n);
  for (std::size_t i = 0; i < n; ++i) results[i].z_best = z0[i], alive[i] = static_cast<int>(i);
  const bool halving = stage.halving && n > kFewestStarts;
  // Rounds after the first: until kFewestStarts are left.
  int rounds = 0;
  for (std::size_t left = n; halving && left > kFewestStarts; left = (left + 1) / 2) ++rounds;
  const auto run = [&](const std::vector<std::vector<OptimizerSpec>>& optimizers, int round, const std::vector<int>& ids) {
    std::vector<StartResult> from;
    for (int i : ids) from.push_back(std::move(results[static_cast<std::size_t>(i)]));
    std::vector<StartResult> done = SearchRound(optimizers, round, space, std::move(from), ids, seed, si, replay,
                                                evaluate, as_ready, on_record, stopped);
    for (std::size_t k = 0; k < ids.size(); ++k) results[static_cast<std::size_t>(ids[k])] = std::move(done[k]);
  };
  // The first round spends half the starts' budget; every later one the
  // same in all, over half as many starts as the round before.
  const std::vector<OptimizerSpec> first = halving ? Halved(stage.optimizers) : stage.optimizers;
  run(std::vector<std::vector<OptimizerSpec>>(n, first), 0, alive);
  // The rest of the stage's budget, N B less round 0's, shared evenly by the
  // later rounds (the same in all, to the evaluation).
  long chain = 0, chain0 = 0;
  for (const OptimizerSpec& o : stage.optimizers) chain += o.max_evals;
  for (const OptimizerSpec& o : first) chain0 += o.max_evals;
  const long rest = static_cast<long>(n) * (chain - chain0);
  std::vector<int> lineage = alive;  // with forks: the start each searcher continues
  const std::vector<int> everyone = alive;
  for (int round = 1; round <= rounds; ++round) {
    bool interrupted = false;
    for (int i : alive) interrupted = interrupted || results[static_cast<std::size_t>(i)].interrupted;
    if (interrupted || stopped()) break;
    const long share = rest * round / rounds - rest * (round - 1) / rounds;
    if (stage.fork_spread > 0) {
      Fork(stage.fork_spread, space, seed, si, round, &lineage, &results);
      run(Shared(stage.optimizers.back(), share, n), round, everyone);
      continue;
    }
    alive = Better(results, alive, (alive.size() + 1) / 2);
    run(Shared(stage.optimizers.back(), share, alive.size()), round, alive);
  }
  return results;
}

}  // namespace twbmr
