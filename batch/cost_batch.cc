#include "batch/cost_batch.h"

#include "batch/run_codec.h"

#include <algorithm>
#include <stdexcept>

namespace twbmr {
namespace {

// A run's end as doubles: pruned, its partial cost, its metrics.
constexpr int kEndWidth = 2 + kMetricsWidth;

void EncodeEnd(const RunEnd& end, double* out) {
  out[0] = end.pruned ? 1 : 0;
  out[1] = end.partial;
  EncodeMetrics(end.metrics, out + 2);
}

RunEnd DecodeEnd(const double* in) {
  RunEnd end;
  end.pruned = in[0] != 0;
  end.partial = in[1];
  end.metrics = DecodeMetrics(in + 2);
  return end;
}

// Lane batches that give every worker one where the runs allow: the widest
// such, then as narrow as the same number of batches allows, so that they
// are even (16 candidates of one scenario keep two workers at 8 lanes each,
// 8 at 4 each; 1 candidate of 6 scenarios is a batch per time line).
std::vector<std::vector<CandidateRun>> Planned(const Objective& objective, std::size_t n, int workers) {
  int width = Lanes();
  std::size_t count = objective.CandidateBatches(n, width).size();
  for (int w = width - 1; w >= 1 && static_cast<int>(count) < workers; --w) {
    width = w;
    count = objective.CandidateBatches(n, width).size();
  }
  while (width > 1 && objective.CandidateBatches(n, width - 1).size() == count) --width;
  return objective.CandidateBatches(n, width);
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
  // Every run of every candidate as a lane of its own (Objective::
  // CandidateBatches): a lane's end does not depend on its neighbours, so
  // the plan only decides how busy the workers are.
  std::vector<GainSet> sets;
  std::vector<bool> apply;
  std::vector<double> bounds;
  for (const CostRequest& r : requests) {
    sets.push_back(r.set);
    apply.push_back(r.apply_options);
    bounds.push_back(r.bound);
  }
  const std::vector<std::vector<CandidateRun>> batches = Planned(objective, requests.size(), evaluator.workers());
  std::size_t widest = 1;
  for (const auto& b : batches) widest = std::max(widest, b.size());
  const int width = static_cast<int>(widest) * kEndWidth;
  const std::vector<double> flat = evaluator.Map(static_cast<int>(batches.size()), width, [&](int t, double* out) {
    const std::vector<RunEnd> ends = objective.RunCandidates(batches[static_cast<std::size_t>(t)], sets, apply, bounds);
    for (std::size_t j = 0; j < ends.size(); ++j) EncodeEnd(ends[j], out + j * kEndWidth);
  });
  std::vector<std::vector<RunEnd>> ends(requests.size(), std::vector<RunEnd>(objective.scenarios().size()));
  for (std::size_t t = 0; t < batches.size(); ++t) {
    const double* row = flat.data() + t * static_cast<std::size_t>(width);
    for (std::size_t j = 0; j < batches[t].size(); ++j) {
      ends[batches[t][j].candidate][batches[t][j].scenario] = DecodeEnd(row + j * kEndWidth);
    }
  }
  std::vector<Evaluation> out;
  out.reserve(requests.size());
  for (const std::vector<RunEnd>& e : ends) {
    Evaluation ev = objective.FromEnds(e);
    ev.metrics.clear();  // as the other costs of a batch: without per-scenario metrics
    out.push_back(std::move(ev));
  }
  return out;
}

}  // namespace twbmr
