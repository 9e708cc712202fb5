// The costs of a batch of candidate gain sets under one objective, through a
// BatchEvaluator: how every search (tuning stages, sweeps, the search
// benchmark) evaluates.
#pragma once

#include <limits>
#include <vector>

#include "batch/batch_evaluator.h"
#include "objectives/objective.h"

namespace twbmr {

struct CostRequest {
  GainSet set;
  bool apply_options = false;  // run with the set's boundary_layer and eps
  // Prune once the cost is known to exceed this (a searcher's own best
  // before the batch, so that the answer does not depend on the schedule).
  double bound = std::numeric_limits<double>::infinity();
};

// Evaluations in request order, without per-scenario metrics. A cost over
// plant samples is spread run by run, each request's runs combined after.
std::vector<Evaluation> EvaluateCosts(const BatchEvaluator& evaluator, const Objective& objective,
                                      const std::vector<CostRequest>& requests);

}  // namespace twbmr
