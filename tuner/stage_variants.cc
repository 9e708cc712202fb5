#include "tuner/stage_variants.h"

#include <algorithm>

namespace twbmr {

namespace {

Requirement HardBound(const std::string& metric, double bound) {
  Requirement q;
  q.metric = metric;
  q.max = bound;
  q.weight = kHardWeight;
  q.hard = true;
  return q;
}

}  // namespace

StageSpec WithHardBound(StageSpec stage, const std::string& metric, double bound) {
  bool found = false;
  for (Requirement& r : stage.cost.requirements) {
    if (r.metric == metric) {
      r.max = bound, r.weight = kHardWeight, r.hard = true, found = true;
    } else {
      r.weight = std::min(r.weight, kSoftWeight);
    }
  }
  if (!found) stage.cost.requirements.push_back(HardBound(metric, bound));
  return stage;
}

StageSpec WithHardSettling(StageSpec stage, double settle) {
  bool found = false;
  for (Requirement& r : stage.cost.requirements) {
    if (r.metric == "settle_all") r.max = settle, r.weight = std::max(r.weight, kHardWeight), r.hard = true, found = true;
  }
  if (!found) stage.cost.requirements.push_back(HardBound("settle_all", settle));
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
