#include "tuner/stage_outcome.h"

#include <algorithm>

#include "io/job_reader.h"
#include "objectives/metrics.h"

namespace twbmr {

StageOutcome MeasureOnStage(const Job& job, const CostSpec& cost, const GainSet& set, const std::string& metric) {
  StageOutcome out;
  for (const Scenario& sc : ResolveScenarios(job, cost)) {
    const RunMetrics m = EvaluateScenario(job.plant, set.gains, WithOptions(sc, set));
    out.up = out.up && !Failed(m.outcome);
    out.settle = std::max(out.settle, ReportedMetric(m, "settle_all"));
    out.overshoot = std::max(out.overshoot, m.overshoot_alpha);
    out.peak = std::max(out.peak, m.peak_torque);
    if (!metric.empty()) out.swept = std::max(out.swept, MetricByName(m, metric));
  }
  return out;
}

}  // namespace twbmr
