// The metric set of a run (docs/model.md §7), written once. Each entry is
//   X(name, unit, finish, quoted)
// name:   the field of RunMetrics and of its running sums, and the metric's
//         public name in jobs, CSV and YAML files and reports;
// unit:   as the reports print it;
// finish: how the running value becomes the metric at the end of a run
//         (MetricFinish);
// quoted: whether a Monte-Carlo summary quotes it beside the metrics its
//         requirements name.
// RunMetrics, the running sums, their lanes' extraction, the finishing, the
// codec that carries metrics between ranks and the metric names are all
// generated from these two tables; adding a metric is one entry here and its
// accumulation in MetricsObserverT::Observe (core/run_metrics.h).
#pragma once

namespace twbmr {

// How a running value becomes its metric over a run of duration T.
enum class MetricFinish {
  kAsIs,              // the value itself: an integral, a maximum, a time
  kPerDuration,       // divided by T: a rate over the run
  kPerHalfDuration,   // divided by T/2: a rate over the run's second half
  kPerRow,            // divided by the rows counted: a fraction of the samples
};

// The metrics of each of the five error signals (Signal), named
// `<metric>_<signal>`: iae_alpha, settle_e_x, ... (z: the signal's unit)
#define TWBMR_SIGNAL_METRICS(X) \
  X(iae, "z s", kAsIs, false)                             /* int |z| dt */                                     \
  X(ise, "z^2 s", kAsIs, false)                           /* int z^2 dt */                                     \
  X(itae, "z s^2", kAsIs, false)                          /* int t |z| dt */                                   \
  X(settle, "s", kAsIs, false)                            /* last time |z| > band, 0 when never */

// The metrics of the run as a whole, in the order files list them.
#define TWBMR_RUN_METRICS(X) \
  X(settle_all, "s", kAsIs, true)                         /* last time any signal was outside its band */      \
  X(overshoot_alpha, "rad", kAsIs, true)                  /* swing of alpha past 0 against the sign of alpha(0) */ \
  X(max_abs_alpha, "rad", kAsIs, true)                    /* max |alpha| */                                    \
  X(effort, "N^2 m^2 s", kAsIs, false)                    /* int (T_L^2 + T_R^2) dt */                         \
  X(peak_torque, "N m", kAsIs, true)                      /* max |T_L|, |T_R| */                               \
  X(chatter_u1, "N m/s", kPerDuration, true)              /* sum |u1[k] - u1[k-1]| / T */                      \
  X(chatter_u2, "N m/s", kPerDuration, false)             /* the same for u2 */                                \
  X(t_end, "s", kAsIs, false)                             /* the last row, when it fell for a failed run */    \
  X(chatter_u1_late, "N m/s", kPerHalfDuration, true)     /* pairs from t_{k-1} >= T/2 on, / (T/2) */          \
  X(chatter_u2_late, "N m/s", kPerHalfDuration, true)     /* the same for u2 */                                \
  X(chatter_TL_late, "N m/s", kPerHalfDuration, true)     /* each wheel's own */                               \
  X(chatter_TR_late, "N m/s", kPerHalfDuration, true)     /* each wheel's own */                               \
  X(saturation, "", kPerRow, true)                        /* rows with a wheel at torque_limit */              \
  X(voltage_limit, "", kPerRow, true)                     /* rows with a motor short of the torque asked */

#define TWBMR_COUNT_METRIC(name, unit, finish, quoted) +1
inline constexpr int kNumSignalMetrics = 0 TWBMR_SIGNAL_METRICS(TWBMR_COUNT_METRIC);
inline constexpr int kNumRunMetrics = 0 TWBMR_RUN_METRICS(TWBMR_COUNT_METRIC);
#undef TWBMR_COUNT_METRIC

}  // namespace twbmr

