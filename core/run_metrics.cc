#include "core/run_metrics.h"

#include <algorithm>

namespace twbmr {

RunMetrics FinishMetrics(const MetricSums& s, double duration, Outcome outcome) {
  RunMetrics m;
  m.outcome = outcome;
  m.duration = duration;
  m.t_end = s.t_end;
  for (int i = 0; i < kNumSignals; ++i) m.signal[i] = {s.iae[i], s.ise[i], s.itae[i], s.settle[i]};
  m.overshoot_alpha = s.overshoot_alpha;
  m.max_abs_alpha = s.max_abs_alpha;
  m.effort = s.effort;
  m.peak_torque = s.peak_torque;
  for (const SignalMetrics& sig : m.signal) m.settle_all = std::max(m.settle_all, sig.settle);
  const double T = duration > 0 ? duration : 1.0;
  m.chatter_u1 = s.chatter_u1 / T;
  m.chatter_u2 = s.chatter_u2 / T;
  m.chatter_u1_late = s.late_u1 / (0.5 * T);
  m.chatter_u2_late = s.late_u2 / (0.5 * T);
  m.chatter_TL_late = s.late_TL / (0.5 * T);
  m.chatter_TR_late = s.late_TR / (0.5 * T);
  m.saturation = s.rows > 0 ? s.saturated / s.rows : 0.0;
  if (Failed(outcome)) {
    // A run that fell never settled.
    for (SignalMetrics& sig : m.signal) sig.settle = duration;
    m.settle_all = duration;
  }
  return m;
}

}  // namespace twbmr
