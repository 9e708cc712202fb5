#include "objectives/objective.h"

#include <algorithm>
#include <stdexcept>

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

RunMetrics Objective::EvaluateRun(const GainSet& set, bool apply_options, std::size_t k) const {
  const Scenario& sc = scenarios_[k];
  return EvaluateScenario(nominal_, set.gains, apply_options ? WithOptions(sc, set) : sc, spec_.bands);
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
    std::vector<RunMetrics> runs;
    for (std::size_t k = 0; k < scenarios_.size(); ++k) runs.push_back(EvaluateRun({gains}, false, k));
    return FromRuns(runs);
  }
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

bool Objective::SplitsExactly() const {
  if (OverSamples() || scenarios_.size() < 2) return false;
  for (double w : spec_.scenario_weights) {
    if (!(w >= 0)) return false;
  }
  for (const CostTerm& t : spec_.terms) {
    if (!(t.weight >= 0)) return false;
  }
  return true;
}

int Objective::MaxChecks() const {
  int most = 0;
  for (const Scenario& sc : scenarios_) most = std::max(most, SampleCount(sc.duration, sc.controller.Ts) / kPruneEvery + 1);
  return most;
}

Objective::ScenarioTrace Objective::TraceScenario(const GainSet& set, bool apply_options, std::size_t i, double bound) const {
  const Scenario sc = apply_options ? WithOptions(scenarios_[i], set) : scenarios_[i];
  MetricsAccumulator acc(sc.duration, sc.controller.Ts, spec_.bands);
  ScenarioTrace t;
  const RunSummary summary = Simulate(nominal_, set.gains, sc, [&](const Sample& row) {
    acc.Observe(row);
    if (row.k % kPruneEvery != 0 || row.k == 0) return true;
    t.partial.push_back(ScenarioCost(spec_, acc.Current()));
    return Combine(0, t.partial.back(), i) <= bound;
  });
  t.stopped = summary.outcome == Outcome::kStopped;
  // A run that fails on a check row ends as failed, not pruned (Simulate's
  // failure wins over the sink's stop): that check prunes nothing.
  const bool failed_on_check = Failed(summary.outcome) && (summary.rows - 1) % kPruneEvery == 0 && summary.rows > 1;
  if (failed_on_check) t.partial.pop_back();
  t.metrics = acc.Current(&summary);
  return t;
}

Evaluation Objective::FromTraces(const std::vector<ScenarioTrace>& traces, double bound) const {
  Evaluation ev;
  double total = 0;
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    const ScenarioTrace& t = traces[i];
    for (double p : t.partial) {
      const double partial = Combine(total, p, i);
      if (!(partial <= bound)) {
        ev.pruned = true;
        ev.cost = partial;
        ev.metrics.clear();
        return ev;
      }
    }
    const RunMetrics& m = t.metrics;
    if (Failed(m.outcome) && ev.worst == Outcome::kCompleted) {
      ev.worst = m.outcome;
      ev.failed_scenario = scenarios_[i].name;
      ev.t_fail = m.t_end;
    }
    total = Combine(total, ScenarioCost(spec_, m), i);
    // A trace stops only where the sequential evaluation has stopped before.
    if (t.stopped) throw std::logic_error("Objective::FromTraces: a stopped scenario that prunes nothing");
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
