// The `tuning:` section of a job and the costs it and `robustness:` state:
// stages, their free gains and holds, optimizers, terms and requirements.
#pragma once

#include <vector>

#include "job/job.h"
#include "io/yaml_reader.h"

namespace twbmr {

// A cost: `scenarios: [names]`, `terms: {metric: weight}`,
// `requirements: {metric: {max, weight}}`, `combine: sum|worst`, `weights`.
CostSpec ReadCost(MapReader r, const Job& job);
TuningSpec ReadTuning(MapReader r, const Job& job);
// A stage's `free:` mapping: gain (or boundary_layer, eps, lowpass.<channel>)
// -> {lower, upper, scale}; a cutoff's bounds below the Nyquist rate of Ts.
std::vector<GainBound> ReadFree(MapReader free, double Ts);
// An optimizer: `algorithm` and its settings (max_evals, max_time, xtol_rel,
// population, sigma, initial_step).
OptimizerSpec ReadOptimizer(MapReader r);
// A stage's (or a strategy's) `fork_spread`, a fraction in [0, 1].
void ReadForkSpread(MapReader& r, double* fork_spread);
// A stage's (or a strategy's) `hold:`: gains and the values they are set to.
std::vector<GainHold> ReadHold(MapReader hold);

// The job's scenarios named by a cost, in its order.
std::vector<Scenario> ResolveScenarios(const Job& job, const CostSpec& cost);

}  // namespace twbmr
