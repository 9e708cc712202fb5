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
  if (!r.considered.empty()) {
    IdentificationFile::Consider c;
    for (const ConsideredParameter& q : r.considered) {
      c.names.push_back(kPlantParamNames[q.param]);
      c.std_dev.push_back(q.std_dev);
    }
    for (const ParameterEstimate& e : r.estimates) {
      if (e.param == kDelayParam) continue;
      c.estimates.push_back(EstimateName(e.param));
      c.std_noise.push_back(e.std_noise);
      c.std_consider.push_back(e.std_consider);
    }
    c.sensitivity = r.sensitivity;
    f.consider = c;
  }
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
  if (Estimated(r, kMotorStall) || Estimated(r, kMotorNoLoad)) f.motor = r.motor;
  if (Estimated(r, kFrictionCoulomb)) f.friction = r.friction;
  f.job = p.job_file;
  f.job_hash = p.job_hash;
  f.log = p.log_file;
  f.log_hash = p.log_hash;
  f.ceres_version = CERES_VERSION_STRING;
  return f;
}

// The estimates with their std in its two parts, then how each moves per
// std of each considered parameter: the CAD value worth measuring better is
// the column with the largest entries.
static std::string FormatConsideredEstimatesTable(const IdentifyResult& r) {
  std::string s = "| parameter | initial | estimate | std (total) | from the noise | from the considered | relative std |\n"
                  "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const ParameterEstimate& e : r.estimates) {
    s += fmt::format("| {} | {:.6g} | {:.6g} | {:.3g} | {:.3g} | {:.3g} | {} |\n", EstimateName(e.param), e.initial, e.value,
                     e.std_dev, e.std_noise, e.std_consider, e.RelativeStd());
  }
  s += "\nHow far each estimate moves for one std of each considered parameter (held fixed at the plant's value), "
       "in units of the estimate's std from the noise:\n\n| estimate |";
  for (const ConsideredParameter& q : r.considered) s += fmt::format(" {} (std {:.3g}) |", kPlantParamNames[q.param], q.std_dev);
  s += "\n|---|";
  for (std::size_t j = 0; j < r.considered.size(); ++j) s += "---:|";
  s += "\n";
  for (std::size_t i = 0; i < r.estimates.size(); ++i) {
    const ParameterEstimate& e = r.estimates[i];
    if (e.param == kDelayParam || static_cast<Eigen::Index>(i) >= r.sensitivity.rows()) continue;
    s += fmt::format("| {} |", EstimateName(e.param));
    for (std::size_t j = 0; j < r.considered.size(); ++j) {
      const double moved = r.sensitivity(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) * r.considered[j].std_dev;
      s += fmt::format(" {:+.3g} |", e.std_noise > 0 ? moved / e.std_noise : NAN);
    }
    s += "\n";
  }
  return s;
}

std::string FormatIdentifyYaml(const IdentifyResult& r, const IdentifyProvenance& p) {
  return FormatIdentificationFile(ToIdentificationFile(r, p));
}

std::string FormatEstimatesTable(const IdentifyResult& r) {
  if (!r.considered.empty()) return FormatConsideredEstimatesTable(r);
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
