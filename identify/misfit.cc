#include "identify/misfit.h"

#include <algorithm>

#include <fmt/format.h>

#include "identify/fit.h"
#include "identify/parallel_fits.h"

namespace twbmr {
namespace {

// The plant parameters a job may free.
constexpr const char* kFreeable[] = {"m_p", "c", "I_A", "I_B", "I_C", "J", "K", "L", "m_w"};
// Gauss-Newton steps from the fit with one more parameter free: enough to
// see how far the cost falls, far fewer than a fit.
constexpr int kSteps = 5;
// Freeing a parameter explains the misfit when it lowers the cost by this much.
constexpr double kExplains = 0.1;
// Parameters named in the warning, at most.
constexpr std::size_t kNamed = 3;

bool IsFree(const IdentifySpec& spec, int param) {
  return std::any_of(spec.free.begin(), spec.free.end(), [&](const FreeParameter& f) { return f.param == param; });
}

// The spec started from the fit, with `param` freed around its fixed value:
// from a thousandth to a thousand times it (from 0 for the damping and K,
// which may vanish), since a job's guess can be off by orders of magnitude.
IdentifySpec WithFreed(const IdentifySpec& spec, const IdentifyResult& fit, int param) {
  IdentifySpec one = StartedFrom(spec, fit);
  const double value = PlantParamAt(fit.plant, param);
  const bool may_vanish = param == PlantParamIndex("c") || param == PlantParamIndex("K");
  const double upper = value > 0 ? 1e3 * value : 10;
  one.free.push_back({param, value, may_vanish ? 0.0 : 1e-3 * value, upper});
  one.max_iterations = kSteps;
  return one;
}

}  // namespace

std::vector<FreeingGain> GainsOfFreeing(const PlantParams& nominal, const IdentifySpec& spec, const LogData& aligned,
                                        const IdentifyResult& fit) {
  std::vector<int> candidates;
  for (const char* name : kFreeable) {
    const int p = PlantParamIndex(name);
    if (!IsFree(spec, p) && PlantParamAt(fit.plant, p) >= 0) candidates.push_back(p);
  }
  std::vector<FreeingGain> gains(candidates.size());
  RunFitsInParallel(0, static_cast<int>(candidates.size()), [&](int i) {
    gains[i] = {candidates[i], fit.final_cost, 0};
    try {
      const IdentifyResult r = FitAtDelay(nominal, WithFreed(spec, fit, candidates[i]), aligned, false, false);
      gains[i].cost = r.final_cost;
      gains[i].reduction = fit.final_cost > 0 ? std::max(0.0, 1 - r.final_cost / fit.final_cost) : 0;
    } catch (const std::exception&) {
      // A parameter that cannot be freed here (too few rows, say) explains nothing.
    }
  });
  std::stable_sort(gains.begin(), gains.end(), [](const FreeingGain& a, const FreeingGain& b) { return a.reduction > b.reduction; });
  return gains;
}

void WarnAboutMisfit(const PlantParams& nominal, const IdentifySpec& spec, const LogData& aligned, IdentifyResult* fit) {
  std::vector<std::string> far;
  for (std::size_t c = 0; c < fit->channels.size(); ++c) {
    if (fit->rms_whitened[c] > kMisfitRatio) far.push_back(fmt::format("{} {:.3g} times", fit->channels[c], fit->rms_whitened[c]));
  }
  if (far.empty()) return;
  std::string residuals;
  for (std::size_t i = 0; i < far.size(); ++i) residuals += (i == 0 ? "" : i + 1 == far.size() ? " and " : ", ") + far[i];
  const std::vector<FreeingGain> gains = GainsOfFreeing(nominal, spec, aligned, *fit);
  if (!gains.empty() && gains[0].reduction >= kExplains) {
    std::string others;
    for (std::size_t i = 1; i < gains.size() && i < kNamed && gains[i].reduction >= kExplains; ++i) {
      others += fmt::format("{}{} by {:.0f} %", others.empty() ? "; freeing " : ", ", RobotParamName(gains[i].param),
                            100 * gains[i].reduction);
    }
    fit->warnings.push_back(fmt::format("the fit leaves residuals of {} the stated noise: freeing {} would lower the cost "
                                        "by {:.0f} %{} (free it in identify.free, or measure it)",
                                        residuals, RobotParamName(gains[0].param), 100 * gains[0].reduction, others));
    return;
  }
  fit->warnings.push_back(fmt::format("the fit leaves residuals of {} the stated noise, and freeing no plant parameter "
                                      "explains it: check the columns' units and scales, the noise levels, and that the "
                                      "log is of this robot",
                                      residuals));
}

}  // namespace twbmr
