// Overshoot fronts beside the paper's report: the unconstrained one
// (pareto/sweep.csv) and those re-tuned under per-wheel torque limits
// (pareto_torque_<N>/sweep.csv, from `twbmr sweep --torque-limit N`), as one
// table and one figure.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct FrontPoint {
  double bound = 0, front = 0, peak = 0;
};

struct Front {
  double limit = 0;  // N m per wheel; 0: none
  std::string folder;
  std::vector<FrontPoint> points;
};

// The fronts that stand in dir: the unconstrained one first, then the
// limits from the loosest down.
std::vector<Front> FindFronts(const std::string& dir);

// The gnuplot commands that draw fronts.png, after `set output`; empty when
// there are fewer than two fronts.
std::string FrontsScript(const std::vector<Front>& fronts);

// The report's section on them (empty when there are fewer than two);
// `failed` says why the report's figures were not drawn, "" when they were.
std::string FrontsSection(const std::vector<Front>& fronts, const std::string& failed);

}  // namespace twbmr
