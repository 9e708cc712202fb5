// What a log's wheels received through the actuator's lag (docs/model.md
// §12), at one time constant, with each quantity's derivative with respect
// to it: identification's residuals take the lag as a parameter, and a
// value at the lag the solver tries next is value + (tau - tau0) d/dtau.
#pragma once

#include <vector>

#include "objectives/log_data.h"
#include "objectives/savitzky_golay.h"

namespace twbmr {

// A time constant at or below this is the ideal actuator (w = u): the lag's
// derivatives vanish there and its exponentials underflow.
inline constexpr double kIdealLag = 1e-7;

struct WheelTorques {
  double tau = 0;
  // w_k: what the wheels receive at each sample time, of u1 and u2. Each of
  // the log's segments starts from w = u, as if its first command had been
  // held before the log began.
  std::vector<double> w1, w2, dw1, dw2;
  // Equation error: the torques the smoothing differentiator sees at sample
  // k, the interval averages of w(t) weighted as its held-input average
  // (zero where its window leaves the segment).
  std::vector<double> filtered1, filtered2, dfiltered1, dfiltered2;

  // sg: the equation error's filter, or nullptr for multiple shooting.
  void Update(const LogData& log, double time_constant, const SavitzkyGolay* sg);
};

}  // namespace twbmr
