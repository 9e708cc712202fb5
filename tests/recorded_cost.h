// A nominal cost from the runs' recorded rows (the row accumulator of
// objectives/metrics.h, not the lanes' one every cost in the tuner comes
// from): the weighted sum of the scenarios' costs, an independent value to
// check costs against.
#pragma once

#include <vector>

#include "core/simulator.h"
#include "objectives/cost.h"
#include "objectives/metrics.h"

namespace twbmr {

inline double CostFromRecordedRows(const PlantParams& plant, const CostSpec& spec,
                                   const std::vector<Scenario>& scenarios, const Gains& gains) {
  double total = 0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    RunSummary summary;
    const std::vector<Sample> rows = RecordRun(plant, gains, scenarios[i], &summary);
    const double w = i < spec.scenario_weights.size() ? spec.scenario_weights[i] : 1.0;
    total += w * ScenarioCost(spec, MetricsOfRows(rows, scenarios[i], summary));
  }
  return total;
}

}  // namespace twbmr
