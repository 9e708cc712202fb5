#include "verify/tune_checks.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "objectives/metrics.h"

namespace twbmr {
namespace {

double Scaled(const GainBound& b, double x) { return b.log_scale ? std::log(x) : x; }

}  // namespace

std::vector<RequirementCheck> CheckRequirements(const CostSpec& cost, const std::vector<std::string>& names,
                                                const std::vector<RunMetrics>& metrics) {
  std::vector<RequirementCheck> out;
  for (const std::string& sc : cost.scenarios) {
    const auto at = std::find(names.begin(), names.end(), sc);
    if (at == names.end() || metrics.empty()) continue;
    const RunMetrics& m = metrics[static_cast<std::size_t>(at - names.begin())];
    for (const Requirement& q : cost.requirements) {
      const double v = ReportedMetric(m, q.metric);
      out.push_back({sc, q.metric, v, q.max, !Failed(m.outcome) && v <= q.max, q.goal});
    }
  }
  return out;
}

bool MissesARequirement(const std::vector<RequirementCheck>& requirements) {
  return std::any_of(requirements.begin(), requirements.end(), [](const RequirementCheck& r) { return !r.met && !r.goal; });
}

std::vector<BoundCheck> ParametersAtBounds(const TuningSpec& tuning, const GainSet& set) {
  const std::array<double, kNumFree> x = FreeCoordinates(set);
  std::vector<BoundCheck> out;
  std::vector<int> seen;
  for (auto stage = tuning.stages.rbegin(); stage != tuning.stages.rend(); ++stage) {
    for (const GainBound& b : stage->free) {
      if (std::find(seen.begin(), seen.end(), b.gain_index) != seen.end()) continue;
      seen.push_back(b.gain_index);
      const double v = x[static_cast<std::size_t>(b.gain_index)];
      const double lo = Scaled(b, b.lower), hi = Scaled(b, b.upper), z = Scaled(b, v);
      const double margin = kAtBoundFraction * (hi - lo);
      if (z <= lo + margin) out.push_back({FreeName(b.gain_index), stage->name, v, b.lower, false});
      if (z >= hi - margin) out.push_back({FreeName(b.gain_index), stage->name, v, b.upper, true});
    }
  }
  std::sort(out.begin(), out.end(), [](const BoundCheck& a, const BoundCheck& b) { return a.parameter < b.parameter; });
  return out;
}

std::string FormatTuneChecks(const std::vector<RequirementCheck>& requirements, const std::vector<BoundCheck>& bounds) {
  std::string s;
  if (!requirements.empty()) {
    s += "the last stage's requirements, the tuned set on the nominal plant:\n";
    for (const RequirementCheck& r : requirements) {
      s += fmt::format("  {:<24} {:<18} {:>12.6g} <= {:<10.6g} {}\n", r.scenario, r.metric, r.value, r.max,
                       r.met ? "met" : r.goal ? "NOT met (a goal)" : "NOT met");
    }
  }
  if (!bounds.empty()) {
    s += "free parameters at a bound (within 0.1 % of the range):\n";
    for (const BoundCheck& b : bounds) {
      s += fmt::format("  {:<20} {:.8g} at its {} bound {:.8g} (stage {})\n", b.parameter, b.value, b.upper ? "upper" : "lower",
                       b.bound, b.stage);
    }
  }
  return s;
}

std::vector<std::string> TuneCheckWarnings(const std::vector<RequirementCheck>& requirements,
                                           const std::vector<BoundCheck>& bounds) {
  std::vector<std::string> w;
  for (const RequirementCheck& r : requirements) {
    if (!r.met) {
      w.push_back(fmt::format("the tuned set misses {}'{} <= {}' in scenario '{}' ({:.6g})", r.goal ? "the goal " : "", r.metric,
                              r.max, r.scenario, r.value));
    }
  }
  for (const BoundCheck& b : bounds) {
    w.push_back(fmt::format("{} ended at its {} bound {:.8g} (stage {}): the search pushes against it; widen it if it is not physical",
                            b.parameter, b.upper ? "upper" : "lower", b.bound, b.stage));
  }
  return w;
}

}  // namespace twbmr
