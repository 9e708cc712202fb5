#include "objectives/objective.h"

#include <algorithm>

namespace twbmr {
namespace {

// Rows between two looks at the partial cost.
constexpr int kPruneEvery = 100;

}  // namespace

Objective::Objective(const PlantParams& nominal, CostSpec spec, std::vector<Scenario> scenarios)
    : nominal_(nominal), spec_(std::move(spec)), scenarios_(std::move(scenarios)) {
  const std::size_t per_scenario = spec_.samples > 0 ? static_cast<std::size_t>(spec_.samples) : 1;
  spec_.scenario_weights.resize(scenarios_.size() / per_scenario, 1.0);
}

double Objective::Combine(double total, double part, std::size_t i) const {
  if (spec_.combine == Combine::kWorst) return std::max(total, part);
  return total + spec_.scenario_weights[i] * part;
}

std::vector<RunMetrics> Objective::EvaluateRuns(const GainSet& set, bool apply_options, std::size_t begin,
                                                std::size_t end) const {
  std::vector<Scenario> with_options;
  if (apply_options) {
    for (std::size_t k = begin; k < end; ++k) with_options.push_back(WithOptions(scenarios_[k], set));
  }
  std::vector<LaneRun> runs;
  for (std::size_t k = begin; k < end; ++k) {
    runs.push_back({apply_options ? &with_options[k - begin] : &scenarios_[k], &set.gains});
  }
  return EvaluateInLanes(nominal_, runs, spec_.bands);
}

std::vector<std::pair<std::size_t, std::size_t>> Objective::RunBatches() const {
  std::vector<LaneRun> runs;
  const Gains none;
  for (const Scenario& sc : scenarios_) runs.push_back({&sc, &none});
  return LaneBatches(runs);
}

Evaluation Objective::FromRuns(const std::vector<RunMetrics>& runs) const {
  Evaluation ev;
  const std::size_t n = static_cast<std::size_t>(spec_.samples);
  double total = 0;
  for (std::size_t i = 0; i * n < scenarios_.size(); ++i) {
    const std::vector<RunMetrics> of_scenario(runs.begin() + static_cast<std::ptrdiff_t>(i * n),
                                              runs.begin() + static_cast<std::ptrdiff_t>((i + 1) * n));
    std::vector<double> costs;
    for (std::size_t j = 0; j < n; ++j) {
      const RunMetrics& m = of_scenario[j];
      if (Failed(m.outcome) && ev.worst == Outcome::kCompleted) {
        ev.worst = m.outcome;
        ev.failed_scenario = scenarios_[i * n + j].name;
        ev.t_fail = m.t_end;
      }
      costs.push_back(ScenarioCost(spec_, m));
    }
    total = Combine(total, AggregateCosts(spec_, costs) + ProbabilisticPenalty(spec_, of_scenario), i);
    ev.metrics.push_back(of_scenario.front());  // plant sample 0 stands for the scenario
  }
  ev.cost = total;
  return ev;
}

Evaluation Objective::Evaluate(const Gains& gains, double bound) const {
  // Over plant samples the cost is not a sum that only grows along one run:
  // no pruning there.
  if (OverSamples()) {
    return FromRuns(EvaluateRuns({gains}, false, 0, scenarios_.size()));
  }
  Evaluation ev;
  ev.metrics.reserve(scenarios_.size());
  double total = 0;
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    const Scenario& sc = scenarios_[i];
    MetricsAccumulator acc(sc, spec_.bands);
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

Evaluation Objective::Evaluate(const GainSet& set, double bound) const {
  Objective with_options = *this;
  for (Scenario& sc : with_options.scenarios_) sc = WithOptions(sc, set);
  return with_options.Evaluate(set.gains, bound);
}

}  // namespace twbmr
