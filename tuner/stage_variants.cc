#include "tuner/stage_variants.h"

#include <algorithm>

namespace twbmr {

StageSpec WithHardBound(StageSpec stage, const std::string& metric, double bound) {
  bool found = false;
  for (Requirement& r : stage.cost.requirements) {
    if (r.metric == metric) {
      r.max = bound, r.weight = kHardWeight, found = true;
    } else {
      r.weight = std::min(r.weight, kSoftWeight);
    }
  }
  if (!found) stage.cost.requirements.push_back({metric, bound, kHardWeight});
  return stage;
}

StageSpec WithHardSettling(StageSpec stage, double settle) {
  bool found = false;
  for (Requirement& r : stage.cost.requirements) {
    if (r.metric == "settle_all") r.max = settle, r.weight = std::max(r.weight, kHardWeight), found = true;
  }
  if (!found) stage.cost.requirements.push_back({"settle_all", settle, kHardWeight});
  return stage;
}

StageSpec WithBudgetScaled(StageSpec stage, double fraction) {
  for (OptimizerSpec& o : stage.optimizers) o.max_evals = std::max(10, static_cast<int>(o.max_evals * fraction));
  if (stage.screen > 0) stage.screen = std::max(stage.starts, static_cast<int>(stage.screen * fraction));
  return stage;
}

void LimitTorque(Job* job, double limit) {
  for (Scenario& sc : job->scenarios) sc.controller.torque_limit = limit;
}

}  // namespace twbmr
