#include "objectives/cost.h"

#include "base/statistics.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

namespace twbmr {

namespace {

// How many of the requirements a single run is held to are hard.
int HardRequirements(const CostSpec& spec) {
  int n = 0;
  for (const Requirement& q : spec.requirements) n += q.hard && !(spec.samples > 0 && q.probability < 1);
  return n;
}

}  // namespace

double ScenarioCost(const CostSpec& spec, const RunMetrics& m) {
  if (Failed(m.outcome)) {
    const double T = m.duration > 0 ? m.duration : 1.0;
    const double fall = 2.0 - std::clamp(m.t_end / T, 0.0, 1.0);
    // A fallen run misses every hard requirement by the fallen ratio; the
    // later it falls, the less it misses.
    const int hard = HardRequirements(spec);
    if (hard > 0) return kInfeasibleCost + hard * (kFallenRequirementRatio - 1.0) + fall;
    return spec.failure_penalty * fall;
  }
  double cost = 0;
  for (const CostTerm& t : spec.terms) cost += t.weight * MetricByName(m, t.metric);
  const std::vector<double> ratios = RequirementRatios(spec, m);
  double violation = 0;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    const Requirement& q = spec.requirements[i];
    if (spec.samples > 0 && q.probability < 1) continue;
    const double excess = std::max(0.0, ratios[i] - 1.0);
    if (q.hard) {
      violation += excess;
    } else {
      cost += q.weight * excess;
    }
  }
  return violation > 0 ? kInfeasibleCost + violation : cost;
}

double AggregateCosts(const CostSpec& spec, std::vector<double> costs) {
  if (spec.aggregate == Aggregate::kWorst) return *std::max_element(costs.begin(), costs.end());
  std::size_t count = costs.size();
  if (spec.aggregate == Aggregate::kCvar) {
    count = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(spec.cvar_alpha * static_cast<double>(costs.size()))));
    std::partial_sort(costs.begin(), costs.begin() + static_cast<std::ptrdiff_t>(count), costs.end(), std::greater<double>());
  }
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += costs[i];  // in index order: the same sum on every machine
  return sum / static_cast<double>(count);
}

int SamplesToMeet(double probability, int n) {
  for (int k = 1; k <= n; ++k) {
    if (WilsonInterval(k, n).first >= probability) return k;
  }
  return n;
}

double ProbabilisticPenalty(const CostSpec& spec, const std::vector<RunMetrics>& samples) {
  double penalty = 0;
  for (const Requirement& q : spec.requirements) {
    if (q.probability >= 1) continue;
    std::vector<double> ratios;
    for (const RunMetrics& m : samples) {
      ratios.push_back(Failed(m.outcome) ? kFallenRequirementRatio : MetricByName(m, q.metric) / q.max);
    }
    std::sort(ratios.begin(), ratios.end());
    const int k = SamplesToMeet(q.probability, static_cast<int>(ratios.size()));
    const double excess = std::max(0.0, ratios[static_cast<std::size_t>(std::max(k, 1) - 1)] - 1.0);
    if (q.hard && excess > 0) {
      penalty += kInfeasibleCost + excess;
    } else {
      penalty += q.weight * excess;
    }
  }
  return penalty;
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
