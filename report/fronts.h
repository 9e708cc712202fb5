// Overshoot fronts beside the paper's report: the unconstrained one
// (pareto/sweep.csv) and those re-tuned under per-wheel torque limits
// (pareto_torque_<N>/sweep.csv, from `twbmr sweep --torque-limit N`), as one
// table and one figure.
#pragma once

#include <string>

namespace twbmr {

// The report's section on them (empty when no front is there); draws
// dir/fronts.png.
std::string FrontsSection(const std::string& dir);

}  // namespace twbmr
