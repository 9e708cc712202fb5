// The sensors' latency, profiled: one fit of the continuous parameters per
// candidate delay, on the same rows, and the delay of the least cost. The
// profile's curvature gives the latency's spread, and its slope in each
// estimate their covariance (docs/identification.md).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <cmath>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "base/input_error.h"
#include "identify/fit.h"
#include "identify/identifier.h"
#include "identify/misfit.h"
#include "identify/parallel_fits.h"
#include "objectives/identify_residuals.h"
#include "objectives/savitzky_golay.h"
#include "objectives/wheel_torques.h"

namespace twbmr {
namespace {

// A likelihood-ratio statistic 2 (cost(d') - cost(d)) below this (chi-square,
// one degree of freedom, 95 %) cannot tell latency d' from d.
constexpr double kTellsApart = 3.84;
// A candidate's solve stops after this many iterations: a wrong latency's
// fit converges slowly and is not needed exactly. The best one and its
// neighbours are solved to convergence, and the best chosen again.
constexpr int kCandidateIterations = 15;

// The start of every candidate's fit. Multiple shooting starts from an
// equation-error fit at delay 0, a few seconds that bring the parameters
// near their values; equation error from its own fit at delay 0. Returns
// that fit when it is one of the candidates.
IdentifySpec WarmStart(const PlantParams& nominal, const IdentifySpec& spec, const LogData& log, bool progress,
                       std::optional<IdentifyResult>* candidate) {
  IdentifySpec first = spec;
  first.method = IdentifyMethod::kEquationError;
  first.loss = spec.method == IdentifyMethod::kEquationError ? spec.loss : LossType::kNone;
  try {
    IdentifyResult fit = FitAtDelay(nominal, first, AlignReadings(log, 0, spec.latency_max), progress);
    const IdentifySpec warm = StartedFrom(spec, fit);
    if (spec.method == IdentifyMethod::kEquationError) *candidate = std::move(fit);
    return warm;
  } catch (const InputError&) {
    return spec;  // a log too short for the smoothing window: the job's start
  }
}

// Every candidate's fit, in parallel from one start. Each is a problem of
// its own, solved on one thread, so the results do not depend on the thread
// count.
std::vector<IdentifyResult> FitEveryDelay(const PlantParams& nominal, const IdentifySpec& spec, const LogData& log,
                                          bool progress) {
  const int n = spec.latency_max + 1;
  std::vector<IdentifyResult> fits(n);
  std::optional<IdentifyResult> at_zero;
  IdentifySpec warm = WarmStart(nominal, spec, log, progress, &at_zero);
  warm.max_iterations = std::min(spec.max_iterations, kCandidateIterations);
  if (at_zero) fits[0] = *at_zero;
  RunFitsInParallel(at_zero ? 1 : 0, n, [&](int d) {
    fits[d] = FitAtDelay(nominal, warm, AlignReadings(log, d, spec.latency_max), false, false);
  });
  return fits;
}

// Where the profile is quadratic, cost(d) = cost(d*) + (d - d*)^2 / (2 var),
// in units of the whitened cost; returns var in samples squared (infinite
// for a flat profile), and for each estimate its slope in d.
double DelayVariance(const std::vector<IdentifyResult>& fits, int best, double std_scale, std::vector<double>* slope) {
  const int n = static_cast<int>(fits.size());
  const int lo = std::max(0, best - 1), hi = std::min(n - 1, best + 1);
  const auto cost = [&](int d) { return fits[d].final_cost / (std_scale * std_scale); };
  double curvature = 0;
  if (lo < best && best < hi) {
    curvature = cost(hi) + cost(lo) - 2 * cost(best);
  } else if (hi > best) {
    curvature = 2 * (cost(hi) - cost(best));
  } else if (lo < best) {
    curvature = 2 * (cost(lo) - cost(best));
  }
  const std::size_t m = fits[best].estimates.size();
  slope->assign(m, 0.0);
  if (hi > lo) {
    for (std::size_t i = 0; i < m; ++i) {
      (*slope)[i] = (fits[hi].estimates[i].value - fits[lo].estimates[i].value) / (hi - lo);
    }
  }
  return curvature > 0 ? 1 / curvature : INFINITY;
}

// The best fit's estimates with the latency appended: the continuous ones'
// covariance widened by what the latency's spread moves them by.
void AppendDelay(const std::vector<IdentifyResult>& fits, int best, IdentifyResult* r) {
  std::vector<double> slope;
  const double var = DelayVariance(fits, best, r->std_scale, &slope);
  const int m = static_cast<int>(r->estimates.size());
  Eigen::MatrixXd cov(m + 1, m + 1);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) cov(i, j) = r->correlation(i, j) * r->estimates[i].std_dev * r->estimates[j].std_dev;
  }
  const double v = std::isfinite(var) ? var : 0.0;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) cov(i, j) += slope[i] * slope[j] * v;
    cov(i, m) = cov(m, i) = slope[i] * v;
  }
  cov(m, m) = v;
  r->estimates.push_back({kDelayParam, 0, static_cast<double>(best), std::sqrt(v), best == 0 || best + 1 == static_cast<int>(fits.size())});
  r->correlation.resize(m + 1, m + 1);
  for (int i = 0; i <= m; ++i) {
    r->estimates[i].std_dev = std::sqrt(std::max(0.0, cov(i, i)));
    for (int j = 0; j <= m; ++j) {
      const double d = std::sqrt(cov(i, i) * cov(j, j));
      r->correlation(i, j) = d > 0 ? cov(i, j) / d : (i == j ? 1.0 : 0.0);
    }
  }
  if (!std::isfinite(var)) {
    r->warnings.push_back(fmt::format("the log cannot tell the latency: the profile's cost is as low or lower beside "
                                      "delay {}; its std is meaningless", best));
  }
}

void WarnAboutTheProfile(const std::vector<IdentifyResult>& fits, int best, const IdentifySpec& spec, IdentifyResult* r) {
  const int n = static_cast<int>(fits.size());
  if (best + 1 == n && n > 1) {
    r->warnings.push_back(fmt::format("the latency is at the profile's end ({} samples): raise {}", best, spec.latency_where));
  }
  for (int d : {best - 1, best + 1}) {
    if (d < 0 || d >= n) continue;
    const double lr = 2 * (fits[d].final_cost - fits[best].final_cost) / (r->std_scale * r->std_scale);
    if (lr < kTellsApart) {
      r->warnings.push_back(fmt::format("the log cannot tell latency {} from {} samples (likelihood ratio {:.3g}, below {}): "
                                        "a lag can stand in for a sample of latency; excite faster, or fix the lag at a "
                                        "measured value",
                                        best, d, lr, kTellsApart));
    }
  }
}

}  // namespace

std::string EstimateName(int param) { return param == kDelayParam ? kDelayName : RobotParamName(param); }

LogData AlignReadings(const LogData& log, int delay, int max_delay) {
  LogData out;
  out.file = log.file;
  out.has_pose = log.has_pose;
  out.Ts = log.Ts;
  out.period_min = log.period_min;
  out.period_max = log.period_max;
  out.columns = log.columns;
  std::vector<double>* const readings[] = {&out.x, &out.y, &out.beta, &out.alpha, &out.v, &out.alpha_dot, &out.beta_dot};
  const std::vector<double>* const from[] = {&log.x, &log.y, &log.beta, &log.alpha, &log.v, &log.alpha_dot, &log.beta_dot};
  for (const auto& [first, last] : log.segments) {
    const int rows = last - first - max_delay;
    if (rows < 2) continue;
    out.segments.emplace_back(out.size(), out.size() + rows);
    for (int j = first; j < first + rows; ++j) {
      out.t.push_back(log.t[j]);
      out.T_L.push_back(log.T_L[j]);
      out.T_R.push_back(log.T_R[j]);
      for (int c = 0; c < 7; ++c) {
        if (!from[c]->empty()) readings[c]->push_back((*from[c])[j + delay]);
      }
    }
  }
  if (out.size() < kMinLogSamples) {
    throw InputError(fmt::format("{}: {} rows are left to fit at a latency of up to {} samples, too few (at least {})",
                                 log.file, out.size(), max_delay, kMinLogSamples));
  }
  return out;
}

IdentifyResult Identify(const PlantParams& nominal, const IdentifySpec& spec, const LogData& log, bool progress) {
  if (spec.latency_max == 0) {
    const LogData aligned = AlignReadings(log, 0, 0);
    IdentifyResult r = FitAtDelay(nominal, spec, aligned, progress);
    WarnAboutMisfit(nominal, spec, aligned, &r);
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<IdentifyResult> fits = FitEveryDelay(nominal, spec, log, progress);
  // The least cost's delay, with it and its neighbours solved to
  // convergence (their costs give the latency's spread); a candidate that
  // drops below the best once converged is the best, and so on.
  const int n = static_cast<int>(fits.size());
  const auto least = [&] {
    int best = 0;
    for (int d = 0; d < n; ++d) {
      if (fits[d].final_cost < fits[best].final_cost) best = d;
    }
    return best;
  };
  int best = least();
  for (bool changed = true; changed;) {
    for (int d : {best - 1, best, best + 1}) {
      if (d < 0 || d >= n || fits[d].termination != "NO_CONVERGENCE") continue;
      fits[d] = FitAtDelay(nominal, StartedFrom(spec, fits[d]), AlignReadings(log, d, spec.latency_max), false, false);
    }
    const int again = least();
    changed = again != best;
    best = again;
  }
  const LogData aligned = AlignReadings(log, best, spec.latency_max);
  fits[best] = FitAtDelay(nominal, StartedFrom(spec, fits[best]), aligned, false);
  IdentifyResult r = fits[best];
  WarnAboutMisfit(nominal, spec, aligned, &r);
  for (std::size_t i = 0; i < spec.free.size(); ++i) r.estimates[i].initial = spec.free[i].initial;
  r.delay = best;
  r.delay_profiled = true;
  for (int d = 0; d < static_cast<int>(fits.size()); ++d) {
    r.profile.push_back({d, fits[d].final_cost, fits[d].time_constant});
    r.interrupted = r.interrupted || fits[d].interrupted;
    if (progress) {
      std::cerr << fmt::format("latency {:>2} samples: cost {:.10g}, lag {:.4g} s ({} iterations, {:.1f} s)\n", d,
                               fits[d].final_cost, fits[d].time_constant, fits[d].iterations, fits[d].seconds);
    }
  }
  AppendDelay(fits, best, &r);
  WarnAboutTheProfile(fits, best, spec, &r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<Eigen::Vector4d> ResimulateInSegments(const IdentifyResult& r, const LogData& log, double segment) {
  const int length = std::max(1, static_cast<int>(std::lround(segment / log.Ts)));
  std::vector<Eigen::Vector4d> out(log.size());
  WheelTorques torques;
  torques.Update(log, r.time_constant, nullptr);
  // Each stretch starts from the smoothed logged state: the raw one carries
  // the sensor noise, which the unstable plant would amplify.
  const SavitzkyGolay sg(51, 3);
  const std::vector<double>* channel[kShootSize] = {&log.v, &log.alpha, &log.alpha_dot, &log.beta_dot};
  const double bias[kShootSize] = {r.bias[kBiasV - kBiasAlpha], r.bias[0], r.bias[kBiasAlphaDot - kBiasAlpha],
                                   r.bias[kBiasBetaDot - kBiasAlpha]};
  // The fitted motor and gearbox, as the residuals drive the wheels.
  DriveShape drive;
  drive.motor = r.motor.present;
  drive.drive = r.motor.drive;
  drive.friction = r.friction.coulomb > 0;
  drive.smoothing = r.friction.smoothing;
  double theta[kNumRobotParams] = {};
  theta[kMotorStall] = r.motor.stall_torque;
  theta[kMotorNoLoad] = r.motor.no_load_speed;
  theta[kFrictionCoulomb] = r.friction.coulomb;
  for (const auto& [first, last] : log.segments) {
    State s = State::Zero();
    double w1 = 0, w2 = 0;
    for (int k = first; k < last; ++k) {
      if ((k - first) % length == 0) {
        const bool inside = k - sg.half() >= first && k + sg.half() < last;
        for (int c = 0; c < kShootSize; ++c) {
          s[kShootStateIndex[c]] = (inside ? sg.Smooth(*channel[c], k) : (*channel[c])[k]) - bias[c];
        }
        w1 = torques.w1[k], w2 = torques.w2[k];
      }
      for (int c = 0; c < kShootSize; ++c) out[k][c] = s[kShootStateIndex[c]] + bias[c];
      if (k + 1 == last) break;
      const bool ideal = r.time_constant <= kIdealLag;
      const LaggedInputs<double> inputs(log.u1(k), log.u2(k), w1, w2, r.time_constant, log.t[k], log.h(k), ideal);
      s = StepOnLog(r.plant, s, inputs, &drive, theta, log.t[k], log.h(k));
      std::tie(w1, w2) = inputs.End();
    }
  }
  return out;
}

}  // namespace twbmr
