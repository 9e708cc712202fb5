// NLopt's derivative-free algorithms (GN_*, LN_*) as a stage's optimizers.
// NLopt sees a plain C callback; nothing thrown inside it escapes (the
// exception trampoline of STYLE.md), and the best point is tracked by the
// searcher because some algorithms return their last one.
#pragma once

#include <string>

#include "job/tuning_spec.h"
#include "tuner/searcher.h"

namespace twbmr {

// Whether the name is NLopt's (GN_..., LN_..., ...).
bool IsNloptAlgorithm(const std::string& name);

// NLopt's word on an optimizer before any run: an algorithm it does not
// know, one that needs derivatives, or settings it refuses are InputErrors
// naming the job's key (exit 2), not failed searches.
void CheckNloptOptimizer(const OptimizerSpec& spec, const SearchSpace& space);

// One run of the algorithm from the searcher's best point so far (its start
// the first time); returns NLopt's termination name.
std::string RunNlopt(const OptimizerSpec& spec, unsigned long seed, Searcher* searcher);

}  // namespace twbmr
