// How a tuned set does on what a stage's cost runs: the worst over those
// runs (the robust samples included), with the controller options the set
// was tuned with. Sweeps and the search benchmark measure their results so.
#pragma once

#include <string>

#include "core/gain_set.h"
#include "job/job.h"

namespace twbmr {

struct StageOutcome {
  bool up = true;  // no run fell or broke down
  double settle = 0, overshoot = 0, peak = 0;  // settle_all, overshoot_alpha, peak_torque
  double swept = 0;  // the metric asked for, 0 when none
};

StageOutcome MeasureOnStage(const Job& job, const CostSpec& cost, const GainSet& set, const std::string& metric = "");

}  // namespace twbmr
