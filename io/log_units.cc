#include "io/log_units.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/input_error.h"

namespace twbmr {
namespace {

// The windows span this much time: long enough that an angle's noise is
// small beside its increment, short enough that a rate's bias adds little.
constexpr double kWindow = 0.02;  // s
// A slope outside [1/kUnitsOff, kUnitsOff] is a unit mix-up, not noise or a
// rate's bias: the mix-ups are a factor of 57.3.
constexpr double kUnitsOff = 3;
constexpr double kDegree = M_PI / 180;
// Without the yaw in the log, the yaw rate has no angle to agree with: a
// balancing robot turning faster than a turn a second is taken as degrees
// per second read as radians (a log with the yaw read is checked by its
// derivative instead).
constexpr double kFastestYawRate = 2 * M_PI;  // rad/s

std::string Column(const LogLayout& layout, int signal) {
  const LogColumn& c = layout.columns[signal];
  return c.where.empty() ? fmt::format("column {}", c.column)
                         : fmt::format("column {} ({})", c.column, c.where);
}

// The scale the column needs: its own times the factor its numbers are off by.
std::string Needs(const LogLayout& layout, int signal, double factor) {
  return fmt::format("scale: {:.17g}", layout.columns[signal].scale * factor);
}

// The factor a column's numbers are off by, snapped to a degree-radian
// mix-up where it is one.
double Snap(double factor) {
  for (double unit : {kDegree, 1 / kDegree}) {
    if (std::abs(factor / unit - 1) < 0.1) return unit;
  }
  return factor;
}

void CheckRate(const LogData& log, const LogLayout& layout, int angle_signal, const std::vector<double>& angle,
               int rate_signal, const std::vector<double>& rate, bool wraps) {
  const double s = RateSlope(log, angle, rate, wraps);
  if (!(s > kUnitsOff || s < 1 / kUnitsOff)) return;  // consistent, or the angle barely moves (NaN)
  // The column whose numbers are too large is the one read in the wrong unit.
  const bool angle_off = s > 1;
  const int off = angle_off ? angle_signal : rate_signal;
  const int other = angle_off ? rate_signal : angle_signal;
  throw InputError(fmt::format(
      "{}:1: {}: its values are {:.3g} times what {} implies ({} changes {:.3g} times as fast as {} integrates to); "
      "a column in degrees needs `{}`",
      log.file, Column(layout, off), angle_off ? s : 1 / s, Column(layout, other), kLogSignalNames[angle_signal], s,
      kLogSignalNames[rate_signal], Needs(layout, off, Snap(angle_off ? 1 / s : s))));
}

}  // namespace

double RateSlope(const LogData& log, const std::vector<double>& angle, const std::vector<double>& rate, bool wraps) {
  double sxy = 0, sxx = 0, syy = 0;
  for (const auto& [first, last] : log.segments) {
    int k = first;
    while (k + 1 < last) {
      int m = k;
      double integral = 0;
      while (m + 1 < last && log.t[m] - log.t[k] < kWindow) {
        integral += 0.5 * (rate[m] + rate[m + 1]) * (log.t[m + 1] - log.t[m]);
        ++m;
      }
      if (m == k) break;
      double increment = angle[m] - angle[k];
      if (wraps) increment = std::remainder(increment, 2 * M_PI);
      sxy += integral * increment, sxx += integral * integral, syy += increment * increment;
      k = m;
    }
  }
  // An angle that moves by less than its rate's noise over the log tells nothing.
  if (sxx <= 0 || syy <= 1e-12) return NAN;
  return sxy / sxx;
}

void CheckLogUnits(const LogData& log, const LogLayout& layout) {
  double peak = 0;
  for (double a : log.alpha) peak = std::max(peak, std::abs(a));
  if (peak >= M_PI / 2) {
    throw InputError(fmt::format("{}:1: {}: the pitch reaches {:.4g}, beyond 90 degrees (pi/2 rad), which a robot that "
                                 "stands cannot log in radians; a column in degrees needs `{}`",
                                 log.file, Column(layout, kLogSigAlpha), peak, Needs(layout, kLogSigAlpha, kDegree)));
  }
  CheckRate(log, layout, kLogSigAlpha, log.alpha, kLogSigAlphaDot, log.alpha_dot, false);
  if (log.has_pose) return CheckRate(log, layout, kLogSigBeta, log.beta, kLogSigBetaDot, log.beta_dot, true);
  double fastest = 0;
  for (double r : log.beta_dot) fastest = std::max(fastest, std::abs(r));
  if (fastest > kFastestYawRate) {
    throw InputError(fmt::format("{}:1: {}: the yaw rate reaches {:.4g}, over a turn a second in rad/s; a column in "
                                 "degrees per second needs `{}` (with the yaw's column read too, its derivative decides)",
                                 log.file, Column(layout, kLogSigBetaDot), fastest, Needs(layout, kLogSigBetaDot, kDegree)));
  }
}

}  // namespace twbmr
