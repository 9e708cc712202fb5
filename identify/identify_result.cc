#include "identify/identify_result.h"

#include <cmath>
#include <iterator>

#include <ceres/version.h>
#include <fmt/format.h>

#include "io/identification_file.h"

namespace twbmr {
namespace {

const char* MethodName(IdentifyMethod m) {
  return m == IdentifyMethod::kEquationError ? "equation_error" : "multiple_shooting";
}

bool Estimated(const IdentifyResult& r, int param) {
  for (const ParameterEstimate& e : r.estimates) {
    if (e.param == param) return true;
  }
  return false;
}

}  // namespace

IdentificationFile ToIdentificationFile(const IdentifyResult& r, const IdentifyProvenance& p) {
  IdentificationFile f;
  f.title = fmt::format("{} identified by twbmr identify{}.",
                        r.delay_profiled || Estimated(r, kActuatorTau) ? "Robot parameters" : "Plant parameters",
                        r.interrupted ? " (INTERRUPTED: best so far)" : "");
  for (const ParameterEstimate& e : r.estimates) {
    IdentificationFile::Estimate out;
    out.name = EstimateName(e.param);
    out.value = e.value;
    out.std_dev = e.std_dev;
    if (e.param != kDelayParam) out.initial = e.initial;
    if (std::isfinite(e.limit_95)) out.at_bound = e.at_lower ? "lower" : "upper", out.limit_95 = e.limit_95;
    f.estimates.push_back(out);
  }
  f.correlation = r.correlation;
  IdentificationFile::Fit& fit = f.fit;
  fit.method = MethodName(r.method);
  fit.residuals = r.residuals;
  fit.iterations = r.iterations;
  fit.termination = r.termination;
  fit.initial_cost = r.initial_cost;
  fit.final_cost = r.final_cost;
  fit.condition = r.condition;
  fit.covariance = r.covariance;
  fit.std_scale = r.std_scale;
  for (std::size_t c = 0; c < r.channels.size(); ++c) fit.rms.emplace_back(r.channels[c], r.rms[c]);
  if (r.delay_profiled) {
    fit.latency_profile.emplace();
    for (const LatencyCandidate& c : r.profile) fit.latency_profile->push_back({c.delay, c.cost, c.time_constant});
  }
  f.interrupted = r.interrupted;
  f.warnings = r.warnings;
  f.plant = r.plant;
  if (r.delay_profiled) f.delay = r.delay;
  for (int b = 0; b < kNumBiases; ++b) {
    if (Estimated(r, kBiasAlpha + b)) f.bias[b] = r.bias[b];
  }
  if (Estimated(r, kActuatorTau)) f.time_constant = r.time_constant;
  f.job = p.job_file;
  f.job_hash = p.job_hash;
  f.log = p.log_file;
  f.log_hash = p.log_hash;
  f.ceres_version = CERES_VERSION_STRING;
  return f;
}

std::string FormatIdentifyYaml(const IdentifyResult& r, const IdentifyProvenance& p) {
  return FormatIdentificationFile(ToIdentificationFile(r, p));
}

std::string FormatEstimatesTable(const IdentifyResult& r) {
  std::string s = "| parameter | initial | estimate | std | relative std |\n|---|---:|---:|---:|---:|\n";
  for (const ParameterEstimate& e : r.estimates) {
    if (std::isfinite(e.limit_95)) {
      s += fmt::format("| {} | {:.6g} | {:.6g} (at its {} bound) | {} {:.3g} at 95 % | |\n", EstimateName(e.param), e.initial,
                       e.value, e.at_lower ? "lower" : "upper", e.at_lower ? "<" : ">", e.limit_95);
      continue;
    }
    s += fmt::format("| {} | {:.6g} | {:.6g} | {:.3g} | {} |\n", EstimateName(e.param), e.initial, e.value, e.std_dev,
                     e.RelativeStd());
  }
  return s;
}

}  // namespace twbmr
