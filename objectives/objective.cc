#include "objectives/objective.h"

#include <algorithm>
#include <cmath>
#include <functional>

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

namespace {

// Stops a lane once its partial cost, a lower bound of its final one, is
// above its bound.
class PruningSink final : public LaneSink {
 public:
  using Partial = std::function<double(std::size_t lane, const RunMetrics& so_far)>;
  PruningSink(double duration, std::vector<double> bounds, Partial partial)
      : duration_(duration), bounds_(std::move(bounds)), partial_(std::move(partial)), last_(bounds_.size(), 0.0) {}
  unsigned OnRow(const LaneRows& rows, const LaneProgress& progress) override {
    if (rows.k == 0) return 0;
    unsigned stop = 0;
    for (std::size_t i = 0; i < bounds_.size(); ++i) {
      if (!(rows.active >> i & 1u) || std::isinf(bounds_[i])) continue;
      // Every term is non-decreasing in time, so this is a lower bound.
      last_[i] = partial_(i, FinishMetrics(progress.Sums(static_cast<int>(i)), duration_, Outcome::kCompleted));
      if (!(last_[i] <= bounds_[i])) stop |= 1u << i;
    }
    return stop;
  }
  double last(std::size_t i) const { return last_[i]; }

 private:
  double duration_;
  std::vector<double> bounds_;
  Partial partial_;
  std::vector<double> last_;
};

}  // namespace

std::vector<Evaluation> Objective::EvaluateEach(const std::vector<GainSet>& sets,
                                                const std::vector<bool>& apply_options,
                                                const std::vector<double>& bounds) const {
  std::vector<Evaluation> out(sets.size());
  if (OverSamples()) {
    // Over plant samples the cost is not a sum that only grows along one run:
    // no pruning there.
    for (std::size_t c = 0; c < sets.size(); ++c) {
      out[c] = FromRuns(EvaluateRuns(sets[c], apply_options[c], 0, scenarios_.size()));
    }
    return out;
  }
  std::vector<double> total(sets.size(), 0.0);
  std::vector<std::size_t> alive(sets.size());
  for (std::size_t c = 0; c < sets.size(); ++c) alive[c] = c;
  for (std::size_t i = 0; i < scenarios_.size() && !alive.empty(); ++i) {
    const Scenario& sc = scenarios_[i];
    std::vector<Scenario> runs;
    for (const std::size_t c : alive) runs.push_back(apply_options[c] ? WithOptions(sc, sets[c]) : sc);
    std::vector<LaneRun> lanes;
    std::vector<double> lane_bounds;
    for (std::size_t j = 0; j < alive.size(); ++j) {
      lanes.push_back({&runs[j], &sets[alive[j]].gains});
      lane_bounds.push_back(bounds[alive[j]]);
    }
    std::vector<std::size_t> still;
    for (const auto& range : LaneBatches(lanes)) {
      const std::size_t begin = range.first, end = range.second;
      const std::vector<LaneRun> batch(lanes.begin() + static_cast<std::ptrdiff_t>(begin),
                                       lanes.begin() + static_cast<std::ptrdiff_t>(end));
      PruningSink sink(sc.duration,
                       std::vector<double>(lane_bounds.begin() + static_cast<std::ptrdiff_t>(begin),
                                           lane_bounds.begin() + static_cast<std::ptrdiff_t>(end)),
                       [&](std::size_t lane, const RunMetrics& so_far) {
                         return Combine(total[alive[begin + lane]], ScenarioCost(spec_, so_far), i);
                       });
      LaneBatchOptions options;
      options.bands = &spec_.bands;
      options.row_stride = kPruneEvery;
      options.sink = &sink;
      const std::vector<LaneResult> results = RunBatch(nominal_, batch, options);
      for (std::size_t j = 0; j < batch.size(); ++j) {
        const std::size_t c = alive[begin + j];
        Evaluation& ev = out[c];
        if (results[j].summary.outcome == Outcome::kStopped) {
          ev.pruned = true;
          ev.cost = sink.last(j);
          ev.metrics.clear();
          continue;
        }
        const RunMetrics m = FinishMetrics(results[j].sums, sc.duration, results[j].summary.outcome);
        if (Failed(m.outcome) && ev.worst == Outcome::kCompleted) {
          ev.worst = m.outcome;
          ev.failed_scenario = sc.name;
          ev.t_fail = m.t_end;
        }
        total[c] = Combine(total[c], ScenarioCost(spec_, m), i);
        ev.metrics.push_back(m);
        still.push_back(c);
      }
    }
    alive = std::move(still);
  }
  for (const std::size_t c : alive) out[c].cost = total[c];
  return out;
}

Evaluation Objective::Evaluate(const Gains& gains, double bound) const {
  return EvaluateEach({GainSet{gains}}, {false}, {bound}).front();
}

Evaluation Objective::Evaluate(const GainSet& set, double bound) const {
  return EvaluateEach({set}, {true}, {bound}).front();
}

}  // namespace twbmr
