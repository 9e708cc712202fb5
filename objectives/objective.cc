#include "objectives/objective.h"

#include <algorithm>

namespace twbmr {
namespace {

// Rows between two looks at the partial cost.
constexpr int kPruneEvery = 100;

}  // namespace

Objective::Objective(const PlantParams& nominal, CostSpec spec, std::vector<Scenario> scenarios)
    : nominal_(nominal), spec_(std::move(spec)), scenarios_(std::move(scenarios)) {
  spec_.scenario_weights.resize(scenarios_.size(), 1.0);
}

double Objective::Combine(double total, double part, std::size_t i) const {
  if (spec_.combine == Combine::kWorst) return std::max(total, part);
  return total + spec_.scenario_weights[i] * part;
}

Evaluation Objective::Evaluate(const Gains& gains, double bound) const {
  Evaluation ev;
  ev.metrics.reserve(scenarios_.size());
  double total = 0;
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    const Scenario& sc = scenarios_[i];
    MetricsAccumulator acc(sc.duration, sc.controller.Ts, spec_.bands);
    double partial = 0;
    const RunSummary summary = Simulate(nominal_, gains, sc, [&](const Sample& row) {
      acc.Observe(row);
      if (row.k % kPruneEvery != 0 || row.k == 0) return true;
      // Every term is non-decreasing in time, so this is a lower bound.
      partial = Combine(total, ScenarioCost(spec_, acc.Current()), i);
      return partial <= bound;
    });
    if (summary.outcome == Outcome::kStopped) {
      ev.pruned = true;
      ev.cost = partial;
      ev.metrics.clear();
      return ev;
    }
    const RunMetrics m = acc.Current(&summary);
    if (Failed(m.outcome) && ev.worst == Outcome::kCompleted) {
      ev.worst = m.outcome;
      ev.failed_scenario = sc.name;
      ev.t_fail = m.t_end;
    }
    total = Combine(total, ScenarioCost(spec_, m), i);
    ev.metrics.push_back(m);
  }
  ev.cost = total;
  return ev;
}

}  // namespace twbmr
