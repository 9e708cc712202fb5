// A search strategy (bench/search.yaml's `strategies:`): how a stage spends a
// budget, as a screening share, starts and a chain of optimizers with their
// shares, and optionally its own box. `twbmr bench --search` compares them;
// `twbmr sweep --strategy` re-tunes a front with one of them.
#pragma once

#include <string>
#include <vector>

#include "io/job_reader.h"

namespace twbmr {

struct StrategyOptimizer {
  OptimizerSpec spec;  // max_evals set per problem from share
  double share = 1;    // of each start's evaluations
};

struct Strategy {
  std::string name;
  double screen = 0;  // fraction of the budget spent screening
  int starts = 1;
  std::vector<StrategyOptimizer> optimizers;
  std::vector<GainBound> free;  // bounds replacing or adding to the stage's (empty: the stage's box)
  std::vector<GainHold> hold;   // gains set and kept out of the search (removed from the box)
  bool halving = false;  // successive halving of the starts (docs/search.md); off: each start its share
  double fork_spread = 0;  // with halving, > 0: forks keep every start running (docs/search.md); 0: none
};

Strategy ReadStrategy(MapReader r);

// The strategy of that name among FILE's `strategies:`; InputError if none.
Strategy LoadStrategy(const std::string& file, const std::string& name);

// The stage searched by the strategy: the same cost, the strategy's search
// (and box), exactly `budget` evaluations (screening takes what the starts
// leave over).
StageSpec Posed(const StageSpec& stage, const Strategy& s, long budget);

// The strategy a sweep of `stage` of the job at job_path searches with when
// none is named: FILE's `sweep_strategy`, where one of FILE's problems with
// a `bound:` poses that job's stage (what the strategy won); empty otherwise,
// and when FILE does not exist.
std::string SweepDefaultStrategy(const std::string& file, const std::string& job_path, const std::string& stage);

}  // namespace twbmr
