// One multistart of one stage: the stage's NLopt algorithms in sequence, each
// from the best point so far. NLopt sees a plain C callback; nothing thrown
// inside it escapes (the exception trampoline of STYLE.md), and the best point
// is tracked here because some algorithms return their last one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "objectives/objective.h"
#include "tuner/search_space.h"

namespace twbmr {

struct HistoryRow {
  int stage = 0;
  int start = 0;
  int evaluation = 0;  // within the start
  double cost = 0;
  std::string outcome;
  std::vector<double> z;  // the point, in search coordinates (checkpoints replay it)
};

struct StartResult {
  std::vector<double> z_best;
  double best_cost = std::numeric_limits<double>::infinity();
  bool best_stays_up = false;  // the best point's runs all completed
  std::vector<HistoryRow> history;
  std::vector<std::string> terminations;  // one per optimizer, NLopt's result name
  bool interrupted = false;
  int replayed = 0;  // evaluations taken from a checkpoint instead of simulated
};

// NLopt's word on an optimizer before any run: an algorithm it does not
// know, one that needs derivatives, or settings it refuses are InputErrors
// naming the job's key (exit 2), not failed searches.
void CheckOptimizer(const OptimizerSpec& spec, const SearchSpace& space);

// on_evaluation is called after every evaluation (progress display). replay,
// when given, is this start's history from an interrupted run: NLopt asks the
// same points again (everything is seeded), and while they match bit for bit
// their recorded results are used instead of simulating.
StartResult RunStart(const Objective& objective, const SearchSpace& space, const std::vector<OptimizerSpec>& optimizers,
                     const std::vector<double>& z0, unsigned long seed, int stage, int start,
                     const std::function<void(double cost)>& on_evaluation,
                     const std::vector<HistoryRow>* replay = nullptr);

}  // namespace twbmr
