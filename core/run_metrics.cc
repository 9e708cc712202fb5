#include "core/run_metrics.h"

namespace twbmr {
namespace {

double Finish(MetricFinish finish, double value, double T, double rows) {
  switch (finish) {
    case MetricFinish::kAsIs: return value;
    case MetricFinish::kPerDuration: return value / T;
    case MetricFinish::kPerHalfDuration: return value / (0.5 * T);
    case MetricFinish::kPerRow: return rows > 0 ? value / rows : 0.0;
  }
  return value;
}

}  // namespace

RunMetrics FinishMetrics(const MetricSums& s, double duration, Outcome outcome) {
  RunMetrics m;
  m.outcome = outcome;
  m.duration = duration;
  const double T = duration > 0 ? duration : 1.0;
#define TWBMR_FINISH_SIGNAL(name, unit, finish, quoted) \
  for (int i = 0; i < kNumSignals; ++i) m.signal[i].name = Finish(MetricFinish::finish, s.name[i], T, s.rows);
#define TWBMR_FINISH_RUN(name, unit, finish, quoted) m.name = Finish(MetricFinish::finish, s.name, T, s.rows);
  TWBMR_SIGNAL_METRICS(TWBMR_FINISH_SIGNAL)
  TWBMR_RUN_METRICS(TWBMR_FINISH_RUN)
#undef TWBMR_FINISH_SIGNAL
#undef TWBMR_FINISH_RUN
  if (Failed(outcome)) {
    // A run that fell never settled.
    for (SignalMetrics& sig : m.signal) sig.settle = duration;
    m.settle_all = duration;
  }
  return m;
}

}  // namespace twbmr
