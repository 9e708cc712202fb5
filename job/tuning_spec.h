// What `twbmr tune` searches (the job's `tuning:` section): stages run in
// order, each freeing some gains (the others frozen at their current values)
// and searching them with a global then a local NLopt algorithm.
#pragma once

#include <string>
#include <vector>

#include "objectives/cost.h"

namespace twbmr {

// Search interval of one free gain; log scale searches log(gain).
struct GainBound {
  int gain_index = 0;  // into kGainNames
  double lower = 0;
  double upper = 1;
  bool log_scale = false;
};

// A gain a stage sets before it searches and keeps there (e.g. the terminal
// terms at 0 for a linear sliding surface).
struct GainHold {
  int gain_index = 0;  // into kGainNames
  double value = 0;
};

struct OptimizerSpec {
  std::string algorithm;   // NLopt's name (GN_CRS2_LM, LN_SBPLX, ...) or pagmo's (cmaes, xnes, sade, de1220, pso_gen)
  int max_evals = 1000;    // per start, spent exactly by pagmo's methods
  int population = 0;      // pagmo's methods: individuals per generation (0: the method's default)
  double sigma = 0.2;      // cmaes, xnes: initial step, a fraction of each coordinate's range
  // NLopt's local methods: their first step, a fraction of each
  // coordinate's range (0: NLopt's own choice, a quarter of the range or so).
  double initial_step = 0;
  double max_time = 0;     // s per start; 0: no limit
  double xtol_rel = 1e-6;  // local algorithms only (global ones ignore tolerances)
  std::string where;       // "file:line:col: key.path" of the algorithm, for NLopt's refusals
};

struct StageSpec {
  std::string name;
  std::vector<GainBound> free;
  std::vector<GainHold> hold;  // set before the search, not free
  CostSpec cost;
  std::vector<OptimizerSpec> optimizers;  // run in sequence, each from the previous best
  int starts = 4;  // independent multistarts: start 0 from the current gains, the others drawn at random
  // Where starts 1.. are drawn: a box around the current gains of this
  // fraction of each coordinate's range (1: the whole bounds).
  double start_spread = 1.0;
  // Points of a quasi-random screening design evaluated first; its best
  // `starts` points are the starts (0: no screening).
  int screen = 0;
  // Successive halving of the starts (docs/search.md): every start runs the
  // optimizers on half their budgets, then the better half of the starts
  // continue with the last optimizer from their best point, then the better
  // half of those, each round spending what the first did, down to one.
  bool halving = true;
  // With halving, fork_spread > 0 keeps every round at `starts` searchers:
  // each surviving start is continued by starts / survivors forks, the first
  // from its best point, the others from points drawn in a box of this
  // fraction of each coordinate's range around it (docs/search.md).
  double fork_spread = 0;
};

struct TuningSpec {
  unsigned long seed = 1;
  std::vector<StageSpec> stages;
};

}  // namespace twbmr
