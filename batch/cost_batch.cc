#include "batch/cost_batch.h"

#include "batch/run_codec.h"

#include <algorithm>
#include <stdexcept>

namespace twbmr {
namespace {

// An evaluation as doubles: cost, pruned, worst outcome, t_fail, index of the
// failed scenario (-1: none).
constexpr int kWidth = 5;

void Encode(const Evaluation& ev, const Objective& objective, double* out) {
  int failed = -1;
  const std::vector<Scenario>& scenarios = objective.scenarios();
  for (std::size_t i = 0; i < scenarios.size() && failed < 0 && !ev.failed_scenario.empty(); ++i) {
    if (scenarios[i].name == ev.failed_scenario) failed = static_cast<int>(i);
  }
  out[0] = ev.cost;
  out[1] = ev.pruned ? 1 : 0;
  out[2] = static_cast<double>(ev.worst);
  out[3] = ev.t_fail;
  out[4] = failed;
}

Evaluation Decode(const double* in, const Objective& objective) {
  Evaluation ev;
  ev.cost = in[0];
  ev.pruned = in[1] != 0;
  ev.worst = static_cast<Outcome>(static_cast<int>(in[2]));
  ev.t_fail = in[3];
  if (in[4] >= 0) ev.failed_scenario = objective.scenarios()[static_cast<std::size_t>(in[4])].name;
  return ev;
}

// Over plant samples, every lane batch of every request is a task of its own
// (a robust cost of 3 scenarios x 8 samples is 6 batches of 4 runs on a
// machine of 4 lanes), combined per request afterwards exactly as
// Objective::Evaluate combines them.
std::vector<Evaluation> EvaluateRuns(const BatchEvaluator& evaluator, const Objective& objective,
                                     const std::vector<CostRequest>& requests) {
  const std::size_t runs = objective.scenarios().size();
  const std::vector<std::pair<std::size_t, std::size_t>> batches = objective.RunBatches();
  std::size_t widest = 1;
  for (const auto& [begin, end] : batches) widest = std::max(widest, end - begin);
  const int width = static_cast<int>(widest) * kMetricsWidth;
  const std::vector<double> flat = evaluator.Map(
      static_cast<int>(requests.size() * batches.size()), width, [&](int t, double* out) {
        const CostRequest& r = requests[static_cast<std::size_t>(t) / batches.size()];
        const auto [begin, end] = batches[static_cast<std::size_t>(t) % batches.size()];
        const std::vector<RunMetrics> metrics = objective.EvaluateRuns(r.set, r.apply_options, begin, end);
        for (std::size_t i = 0; i < metrics.size(); ++i) EncodeMetrics(metrics[i], out + i * kMetricsWidth);
      });
  std::vector<Evaluation> out;
  out.reserve(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    std::vector<RunMetrics> metrics;
    for (std::size_t b = 0; b < batches.size(); ++b) {
      const double* row = flat.data() + (i * batches.size() + b) * static_cast<std::size_t>(width);
      for (std::size_t k = batches[b].first; k < batches[b].second; ++k) {
        metrics.push_back(DecodeMetrics(row + (k - batches[b].first) * kMetricsWidth));
      }
    }
    if (metrics.size() != runs) throw std::logic_error("EvaluateRuns: batches do not cover the runs");
    Evaluation ev = objective.FromRuns(metrics);
    ev.metrics.clear();  // as the other costs of a batch: without per-scenario metrics
    out.push_back(std::move(ev));
  }
  return out;
}

}  // namespace

std::vector<Evaluation> EvaluateCosts(const BatchEvaluator& evaluator, const Objective& objective,
                                      const std::vector<CostRequest>& requests) {
  if (objective.OverSamples()) return EvaluateRuns(evaluator, objective, requests);
  // Candidates as lanes: a task is up to Lanes() consecutive requests, and
  // the tasks are a multiple of the workers while the requests last, so that
  // 16 requests keep two workers of 8 lanes busy, 8 keep them at 4 lanes
  // each, 20 at 5. A lane's result does not depend on its neighbours.
  const std::size_t n = std::max<std::size_t>(1, requests.size());
  const std::size_t workers = static_cast<std::size_t>(std::max(1, evaluator.workers()));
  const std::size_t full = (n + static_cast<std::size_t>(Lanes()) - 1) / static_cast<std::size_t>(Lanes());
  const std::size_t split = std::min(n, (full + workers - 1) / workers * workers);
  const std::size_t lanes = (n + split - 1) / split;
  const std::size_t tasks = (requests.size() + lanes - 1) / lanes;
  const int width = static_cast<int>(lanes) * kWidth;
  const std::vector<double> flat = evaluator.Map(static_cast<int>(tasks), width, [&](int t, double* out) {
    const std::size_t begin = static_cast<std::size_t>(t) * lanes, end = std::min(requests.size(), begin + lanes);
    std::vector<GainSet> sets;
    std::vector<bool> apply;
    std::vector<double> bounds;
    for (std::size_t i = begin; i < end; ++i) {
      sets.push_back(requests[i].set);
      apply.push_back(requests[i].apply_options);
      bounds.push_back(requests[i].bound);
    }
    const std::vector<Evaluation> evs = objective.EvaluateEach(sets, apply, bounds);
    for (std::size_t i = 0; i < evs.size(); ++i) Encode(evs[i], objective, out + i * kWidth);
  });
  std::vector<Evaluation> out;
  out.reserve(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const double* task = flat.data() + (i / lanes) * static_cast<std::size_t>(width);
    out.push_back(Decode(task + (i % lanes) * kWidth, objective));
  }
  return out;
}

}  // namespace twbmr
