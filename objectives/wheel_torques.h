// What a log's wheels received through the actuator's lag (docs/model.md
// §12), at one time constant, with each quantity's derivative with respect
// to it: identification's residuals take the lag as a parameter, and a
// value at the lag the solver tries next is value + (tau - tau0) d/dtau.
#pragma once

#include <vector>

#include "core/actuator.h"
#include "objectives/log_data.h"
#include "objectives/savitzky_golay.h"

namespace twbmr {

// The motor's torque at a log's first row is unknown: the log may start with
// the motor at rest, at the first command or mid-run. Whatever it was, its
// part in w_k decays as exp(-(t_k - t_first) / tau), so the residuals start
// once this many of the longest lag the fit may meet have passed: the
// start's part is then below exp(-10) = 5e-5 of the first mismatch at that
// longest lag, and far below at the lags a robot has.
inline constexpr double kLagMemories = 10;

// The first row of the log's segment [first, last) whose wheel torques no
// longer remember the motor's state at `first`, for lags up to longest_lag
// (s); `last` when the segment is shorter than that.
inline int FadedRow(const LogData& log, int first, int last, double longest_lag) {
  if (longest_lag <= kIdealLag) return first;
  int k = first;
  while (k < last && log.t[k] - log.t[first] < kLagMemories * longest_lag) ++k;
  return k;
}

struct WheelTorques {
  double tau = 0;
  // w_k: what the wheels receive at each sample time, of u1 and u2. Each of
  // the log's segments starts from w = u; the residuals begin only where
  // that start is forgotten (FadedRow), so the choice does not matter.
  std::vector<double> w1, w2, dw1, dw2;
  // Equation error: the torques the smoothing differentiator sees at sample
  // k, the interval averages of w(t) weighted as its held-input average
  // (zero where its window leaves the segment).
  std::vector<double> filtered1, filtered2, dfiltered1, dfiltered2;

  // sg: the equation error's filter, or nullptr for multiple shooting.
  void Update(const LogData& log, double time_constant, const SavitzkyGolay* sg);
};

}  // namespace twbmr
