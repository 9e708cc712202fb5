// A sweep (twbmr sweep): one tuning stage re-run once per value, with the
// requirement's bound moved (a Pareto front, e.g. settling time against the
// overshoot bound), or with every scenario's per-wheel torque limit set (the
// smallest limit at which the stage's scenarios still settle by a bound).
// Writes DIR/sweep.csv and a figure of the front. Its front_settle_all
// column is, for a requirement sweep, the fastest set of the whole sweep that
// meets the row's bound; for a torque-limit sweep (where a set is tuned for
// its own clamp), the row's own.
#pragma once

#include <string>
#include <vector>

#include "core/gains.h"

namespace twbmr {

struct SweepSpec {
  std::string job, stage, requirement, out = "sweep_out";
  std::string identified;  // --identified: the robot whose plant and loop the sweep tunes for
  std::vector<double> values, torque_limits;
  double settle = 3.0;  // s, the settling bound the torque-limit search asks for
  double budget = 1.0;  // fraction of the stage's evaluations
  double torque_limit = 0;  // N m per wheel for a requirement sweep (0: none)
  // The strategy of `strategies` each point is searched with: empty, the
  // file's default for this job's stage (its `sweep_strategy`, the winner
  // of its bounded problems), else the stage's own search; "stage", the
  // stage's own.
  std::string strategy;
  std::string strategies = "bench/search.yaml";
  int threads = 0;
  bool quiet = false;
};

// One value's result: the set tuned for it, measured on the stage.
struct SweepPoint {
  double value = 0;   // the bound or the torque limit
  double cost = 0;
  double settle = 0, overshoot = 0, peak = 0;  // worst over the stage's runs
  double swept = 0;   // the swept requirement's metric, worst over them
  double front = 0;   // the best settling of any set of the sweep that meets this bound
  bool up = true;
  Gains gains;
};

// Each search is local and noisy, so a looser bound's own run may settle
// later than a set found for a tighter one. The front is what the sweep as a
// whole knows: for each bound, the fastest set of any of its runs that
// meets it (a set that falls meets none).
void FillFront(std::vector<SweepPoint>* points);

// Runs the sweep, prints a line per point and writes its files; returns the
// exit status (InterruptExitStatus() when interrupted, with the points done).
int RunSweep(const SweepSpec& spec);

}  // namespace twbmr
