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

// Stops a lane once its scenario's cost so far, combined alone (a lower
// bound of the candidate's final cost: every term grows along a run and no
// scenario's cost is negative), is above the candidate's bound.
class PruningSink final : public LaneSink {
 public:
  using Partial = std::function<double(std::size_t lane, const RunMetrics& so_far)>;
  using Alone = std::function<double(std::size_t lane, double partial)>;
  PruningSink(double duration, std::vector<double> bounds, Partial partial, Alone alone)
      : duration_(duration),
        bounds_(std::move(bounds)),
        partial_(std::move(partial)),
        alone_(std::move(alone)),
        last_(bounds_.size(), 0.0) {}
  unsigned OnRow(const LaneRows& rows, const LaneProgress& progress) override {
    if (rows.k == 0) return 0;
    unsigned stop = 0;
    for (std::size_t i = 0; i < bounds_.size(); ++i) {
      if (!(rows.active >> i & 1u) || std::isinf(bounds_[i])) continue;
      last_[i] = partial_(i, FinishMetrics(progress.Sums(static_cast<int>(i)), duration_, Outcome::kCompleted));
      if (!(alone_(i, last_[i]) <= bounds_[i])) stop |= 1u << i;
    }
    return stop;
  }
  double last(std::size_t i) const { return last_[i]; }

 private:
  double duration_;
  std::vector<double> bounds_;
  Partial partial_;
  Alone alone_;
  std::vector<double> last_;
};

}  // namespace

std::vector<std::vector<CandidateRun>> Objective::CandidateBatches(std::size_t n, int width) const {
  std::vector<CandidateRun> order;
  std::vector<LaneRun> lanes;
  const Gains none;
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    for (std::size_t c = 0; c < n; ++c) {
      order.push_back({c, i});
      lanes.push_back({&scenarios_[i], &none});
    }
  }
  std::vector<std::vector<CandidateRun>> batches;
  for (const auto& [begin, end] : LaneBatches(lanes, width)) {
    batches.emplace_back(order.begin() + static_cast<std::ptrdiff_t>(begin),
                         order.begin() + static_cast<std::ptrdiff_t>(end));
  }
  return batches;
}

std::vector<RunEnd> Objective::RunCandidates(const std::vector<CandidateRun>& batch, const std::vector<GainSet>& sets,
                                             const std::vector<bool>& apply_options,
                                             const std::vector<double>& bounds) const {
  std::vector<Scenario> runs;
  runs.reserve(batch.size());
  std::vector<double> lane_bounds;
  for (const CandidateRun& r : batch) {
    const Scenario& sc = scenarios_[r.scenario];
    runs.push_back(apply_options[r.candidate] ? WithOptions(sc, sets[r.candidate]) : sc);
    lane_bounds.push_back(bounds[r.candidate]);
  }
  std::vector<LaneRun> lanes;
  for (std::size_t j = 0; j < batch.size(); ++j) lanes.push_back({&runs[j], &sets[batch[j].candidate].gains});
  const double duration = runs.front().duration;
  PruningSink sink(duration, lane_bounds, [&](std::size_t, const RunMetrics& so_far) {
    return ScenarioCost(spec_, so_far);
  }, [&](std::size_t lane, double partial) { return Combine(0.0, partial, batch[lane].scenario); });
  LaneBatchOptions options;
  options.bands = &spec_.bands;
  options.row_stride = kPruneEvery;
  options.sink = &sink;
  const std::vector<LaneResult> results = RunBatch(nominal_, lanes, options);
  std::vector<RunEnd> ends(batch.size());
  for (std::size_t j = 0; j < batch.size(); ++j) {
    if (results[j].summary.outcome == Outcome::kStopped) {
      ends[j].pruned = true;
      ends[j].partial = sink.last(j);
    } else {
      ends[j].metrics = FinishMetrics(results[j].sums, duration, results[j].summary.outcome);
    }
  }
  return ends;
}

Evaluation Objective::FromEnds(const std::vector<RunEnd>& ends) const {
  Evaluation ev;
  double total = 0;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const RunEnd& end = ends[i];
    if (end.pruned) {
      ev.pruned = true;
      total = Combine(total, end.partial, i);
      continue;
    }
    if (Failed(end.metrics.outcome) && ev.worst == Outcome::kCompleted) {
      ev.worst = end.metrics.outcome;
      ev.failed_scenario = scenarios_[i].name;
      ev.t_fail = end.metrics.t_end;
    }
    total = Combine(total, ScenarioCost(spec_, end.metrics), i);
    ev.metrics.push_back(end.metrics);
  }
  if (ev.pruned) ev.metrics.clear();
  ev.cost = total;
  return ev;
}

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
  std::vector<std::vector<RunEnd>> ends(sets.size(), std::vector<RunEnd>(scenarios_.size()));
  for (const std::vector<CandidateRun>& batch : CandidateBatches(sets.size(), Lanes())) {
    const std::vector<RunEnd> done = RunCandidates(batch, sets, apply_options, bounds);
    for (std::size_t j = 0; j < batch.size(); ++j) ends[batch[j].candidate][batch[j].scenario] = done[j];
  }
  for (std::size_t c = 0; c < sets.size(); ++c) out[c] = FromEnds(ends[c]);
  return out;
}

Evaluation Objective::Evaluate(const Gains& gains, double bound) const {
  return EvaluateEach({GainSet{gains}}, {false}, {bound}).front();
}

Evaluation Objective::Evaluate(const GainSet& set, double bound) const {
  return EvaluateEach({set}, {true}, {bound}).front();
}

}  // namespace twbmr
