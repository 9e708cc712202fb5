#include "objectives/cost.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace twbmr {

double ScenarioCost(const CostSpec& spec, const RunMetrics& m) {
  if (Failed(m.outcome)) {
    const double T = m.duration > 0 ? m.duration : 1.0;
    return spec.failure_penalty * (2.0 - std::clamp(m.t_end / T, 0.0, 1.0));
  }
  double cost = 0;
  for (const CostTerm& t : spec.terms) cost += t.weight * MetricByName(m, t.metric);
  const std::vector<double> ratios = RequirementRatios(spec, m);
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    cost += spec.requirements[i].weight * std::max(0.0, ratios[i] - 1.0);
  }
  return cost;
}

std::vector<double> RequirementRatios(const CostSpec& spec, const RunMetrics& m) {
  std::vector<double> r;
  r.reserve(spec.requirements.size());
  for (const Requirement& q : spec.requirements) r.push_back(MetricByName(m, q.metric) / q.max);
  return r;
}

std::string Evaluation::Describe() const {
  if (pruned) return "pruned";
  if (worst == Outcome::kFell) return fmt::format("fell at {:.3f} s in {}", t_fail, failed_scenario);
  if (worst == Outcome::kNonFinite) return fmt::format("non-finite at {:.3f} s in {}", t_fail, failed_scenario);
  if (worst == Outcome::kSingular) return fmt::format("singular gains in {}", failed_scenario);
  return "completed";
}

}  // namespace twbmr
