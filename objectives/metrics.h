// Run metrics of docs/model.md §7, accumulated row by row so that a partial run already
// gives lower bounds of its final values (pruning in the tuner relies on it).
#pragma once

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/run_metrics.h"
#include "core/simulator.h"

namespace twbmr {

// The paper's balancing criterion: x error, v and alpha all in their bands
// by this time (the latest of their settling times).
inline double BalanceSettle(const RunMetrics& m) {
  return std::max({m.signal[kSigEx].settle, m.signal[kSigV].settle, m.signal[kSigAlpha].settle});
}

// Names and values of the scalar metrics, for cost terms, tables and files.
std::vector<std::string> MetricNames();
// The metric of that name, or NaN for an unknown name.
double MetricByName(const RunMetrics& m, const std::string& name);
bool IsMetricName(const std::string& name);
// Its unit as reports print it ("" for a ratio or an unknown name).
std::string MetricUnit(const std::string& name);
// The metrics a Monte-Carlo summary quotes whatever the requirements name.
std::vector<std::string> QuotedMetricNames();

// A settling time that never came: the run failed, or the signal was still
// outside its band at the last sample.
inline bool NeverSettled(const RunMetrics& m, double settle) { return Failed(m.outcome) || settle >= m.t_end; }

// The metric as files and tables report it: a settling time that never
// came is +inf ("never"). Costs keep MetricByName's finite value, the run's
// length, which still ranks such sets against each other.
double ReportedMetric(const RunMetrics& m, const std::string& name);

// The metrics of a run fed its rows one by one.
class MetricsAccumulator {
 public:
  MetricsAccumulator(const Scenario& sc, const Bands& bands = {});

  void Observe(const Sample& row);
  // The metrics so far; after the last row, the run's metrics.
  RunMetrics Current(const RunSummary* summary = nullptr) const;

 private:
  MetricsObserverT<double, bool> observer_;
};

// Simulates and returns the metrics (no rows kept).
RunMetrics EvaluateScenario(const PlantParams& nominal, const Gains& gains, const Scenario& sc,
                            const Bands& bands = {});

// The metrics of recorded rows (the same as EvaluateScenario's).
RunMetrics MetricsOfRows(const std::vector<Sample>& rows, const Scenario& sc, const RunSummary& summary);

}  // namespace twbmr
