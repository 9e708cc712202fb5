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
};

struct StartResult {
  std::vector<double> z_best;
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<HistoryRow> history;
  std::vector<std::string> terminations;  // one per optimizer, NLopt's result name
  bool interrupted = false;
};

// on_evaluation is called after every evaluation (progress display).
StartResult RunStart(const Objective& objective, const SearchSpace& space, const std::vector<OptimizerSpec>& optimizers,
                     const std::vector<double>& z0, unsigned long seed, int stage, int start,
                     const std::function<void(double cost)>& on_evaluation);

}  // namespace twbmr
