// pagmo2's population methods as a stage's optimizers: CMA-ES with IPOP
// restarts, xNES, self-adaptive DE (sade, de1220) and generational PSO
// (pso_gen, whose whole swarm is evaluated as one batch). A run spends
// exactly its evaluation budget: when a method stops early (its tolerances),
// it restarts, CMA-ES with its population doubled (IPOP).
#pragma once

#include <string>

#include "job/tuning_spec.h"
#include "tuner/searcher.h"

namespace twbmr {

// cmaes, xnes, sade, de1220, pso_gen.
bool IsPagmoAlgorithm(const std::string& name);

// The population size a method takes by default in n dimensions.
int DefaultPopulation(const std::string& algorithm, int n);

// InputErrors naming the job's key for settings pagmo would refuse.
void CheckPagmoOptimizer(const OptimizerSpec& spec, const SearchSpace& space);

// One run from the searcher's best point so far; returns how it ended
// ("BUDGET_SPENT after 2 restarts").
std::string RunPagmo(const OptimizerSpec& spec, unsigned long seed, Searcher* searcher);

}  // namespace twbmr
