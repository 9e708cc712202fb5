// Overshoot fronts beside the paper's report: the unconstrained one
// (pareto/sweep.csv) and those re-tuned under per-wheel torque limits
// (pareto_torque_<N>/sweep.csv, from `twbmr sweep --torque-limit N`), as one
// table and one figure.
#pragma once

#include <string>

namespace twbmr {

// The gnuplot commands that draw dir/fronts.png, after `set output`; empty
// when fewer than two fronts are there.
std::string FrontsScript(const std::string& dir);

// The report's section on them (empty when fewer than two are there);
// `failed` says why the report's figures were not drawn, "" when they were.
std::string FrontsSection(const std::string& dir, const std::string& failed);

}  // namespace twbmr
