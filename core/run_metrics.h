// The metrics of a run (docs/model.md §7), accumulated row by row: a partial
// run already gives lower bounds of its final values, which pruning relies on.
// The accumulation is written once for any lane type: T = double with
// M = bool for one run, or a vector of runs with its mask (core/lanes.h), so
// that one run's metrics are the same bits in either.
#pragma once

#include <cmath>

#include "core/metric_table.h"
#include "core/run_outcome.h"

namespace twbmr {

// Settling bands (docs/model.md §7 defaults).
struct Bands {
  double position = 0.05;  // m, for e_x and e_y
  double speed = 0.05;     // m/s, for v - V_d
  double angle = 0.02;     // rad, for alpha and e_beta
};

// The error signals the metrics watch.
enum Signal : int { kSigEx = 0, kSigEy, kSigEbeta, kSigAlpha, kSigV, kNumSignals };
inline constexpr const char* kSignalNames[kNumSignals] = {"e_x", "e_y", "e_beta", "alpha", "v"};
inline constexpr const char* kSignalUnits[kNumSignals] = {"m", "m", "rad", "rad", "m/s"};

// A field per entry of the tables (core/metric_table.h).
#define TWBMR_METRIC_FIELD(name, unit, finish, quoted) double name = 0;
struct SignalMetrics {
  TWBMR_SIGNAL_METRICS(TWBMR_METRIC_FIELD)
};

struct RunMetrics {
  Outcome outcome = Outcome::kCompleted;
  double duration = 0;  // s, the scenario's
  SignalMetrics signal[kNumSignals];
  TWBMR_RUN_METRICS(TWBMR_METRIC_FIELD)
};
#undef TWBMR_METRIC_FIELD

// f(value) for every metric of m (const or not): each signal's, signal by
// signal, then the run's, in the tables' order.
template <typename Metrics, typename F>
void ForEachMetric(Metrics& m, F f) {
#define TWBMR_SIGNAL_VALUE(name, unit, finish, quoted) f(sig.name);
#define TWBMR_RUN_VALUE(name, unit, finish, quoted) f(m.name);
  for (auto& sig : m.signal) {
    TWBMR_SIGNAL_METRICS(TWBMR_SIGNAL_VALUE)
  }
  TWBMR_RUN_METRICS(TWBMR_RUN_VALUE)
#undef TWBMR_SIGNAL_VALUE
#undef TWBMR_RUN_VALUE
}

// The lane operations the accumulation uses, for one run. A lane type
// provides the same names beside itself.
inline double IfElse(bool c, double a, double b) { return c ? a : b; }
inline double AbsOf(double x) { return std::abs(x); }
inline double MaxOf(double a, double b) { return a < b ? b : a; }  // std::max's choice, NaN included
inline bool BothOf(bool a, bool b) { return a && b; }
inline bool EitherOf(bool a, bool b) { return a || b; }

// The running values behind RunMetrics, one per metric and of the same
// name (before MetricFinish), and the rows counted.
template <typename T>
struct MetricSumsT {
#define TWBMR_SIGNAL_SUM(name, unit, finish, quoted) T name[kNumSignals];
#define TWBMR_RUN_SUM(name, unit, finish, quoted) T name;
  TWBMR_SIGNAL_METRICS(TWBMR_SIGNAL_SUM)
  TWBMR_RUN_METRICS(TWBMR_RUN_SUM)
#undef TWBMR_SIGNAL_SUM
#undef TWBMR_RUN_SUM
  T rows;
};
using MetricSums = MetricSumsT<double>;

// f(a's value, b's value) for every running value of two sums, in the same
// order: how sums are cleared, and how one lane's are read out of a vector's.
template <typename A, typename B, typename F>
void ForEachSum(A& a, B& b, F f) {
#define TWBMR_SIGNAL_PAIR(name, unit, finish, quoted) \
  for (int i = 0; i < kNumSignals; ++i) f(a.name[i], b.name[i]);
#define TWBMR_RUN_PAIR(name, unit, finish, quoted) f(a.name, b.name);
  TWBMR_SIGNAL_METRICS(TWBMR_SIGNAL_PAIR)
  TWBMR_RUN_METRICS(TWBMR_RUN_PAIR)
#undef TWBMR_SIGNAL_PAIR
#undef TWBMR_RUN_PAIR
  f(a.rows, b.rows);
}

// The metrics from the sums of a run of that duration and outcome.
RunMetrics FinishMetrics(const MetricSums& sums, double duration, Outcome outcome);

// Integrals use the left rectangle rule over the samples (the
// zero-order-hold integral of the sampled signal over [0, T]). Rows come at
// the same times for every lane; a lane takes part in a row while `active`.
template <typename T, typename M>
class MetricsObserverT {
 public:
  // torque_limit counts for saturation where has_limit.
  MetricsObserverT(double duration, double Ts, const Bands& bands, const T& torque_limit, const M& has_limit)
      : duration_(duration), Ts_(Ts), limit_(torque_limit), has_limit_(has_limit),
        band_{T(bands.position), T(bands.position), T(bands.angle), T(bands.angle), T(bands.speed)} {
    const T zero(0.0);
    ForEachSum(s_, s_, [&](T& x, const T&) { x = zero; });
    for (int i = 0; i < kNumSignals; ++i) prev_z_[i] = zero;
    alpha0_ = prev_u1_ = prev_u2_ = prev_TL_ = prev_TR_ = prev_effort_ = zero;
  }

  // The row at time t: the error signals z (in Signal order), the tilt, the
  // controls the plant receives and the wheel torques.
  void Observe(double t, const T (&z)[kNumSignals], const T& alpha, const T& u1, const T& u2, const T& T_L,
               const T& T_R, const M& active) {
    if (!have_prev_) alpha0_ = alpha;
    if (have_prev_) {
      // Left rectangle rule: the previous sample holds over [t_{k-1}, t_k).
      const T Ts(Ts_), prev_t(prev_t_);
      for (int i = 0; i < kNumSignals; ++i) {
        const T a = AbsOf(prev_z_[i]);
        Add(active, &s_.iae[i], a * Ts);
        Add(active, &s_.ise[i], a * a * Ts);
        Add(active, &s_.itae[i], prev_t * a * Ts);
      }
      Add(active, &s_.effort, prev_effort_ * Ts);
      const T d1 = AbsOf(u1 - prev_u1_), d2 = AbsOf(u2 - prev_u2_);
      Add(active, &s_.chatter_u1, d1);
      Add(active, &s_.chatter_u2, d2);
      if (prev_t_ >= 0.5 * duration_) {
        Add(active, &s_.chatter_u1_late, d1);
        Add(active, &s_.chatter_u2_late, d2);
        Add(active, &s_.chatter_TL_late, AbsOf(T_L - prev_TL_));
        Add(active, &s_.chatter_TR_late, AbsOf(T_R - prev_TR_));
      }
    }
    const T one(1.0), now(t);
    Add(active, &s_.rows, one);
    const M at_limit = BothOf(has_limit_, EitherOf(AbsOf(T_L) >= limit_, AbsOf(T_R) >= limit_));
    Add(BothOf(active, at_limit), &s_.saturation, one);
    M outside = AbsOf(z[0]) > band_[0];
    for (int i = 0; i < kNumSignals; ++i) {
      const M out_i = AbsOf(z[i]) > band_[i];
      s_.settle[i] = IfElse(BothOf(active, out_i), now, s_.settle[i]);
      outside = EitherOf(outside, out_i);
      prev_z_[i] = z[i];
    }
    // The last time any signal was outside its band: the latest of the five.
    s_.settle_all = IfElse(BothOf(active, outside), now, s_.settle_all);
    const T against = IfElse(alpha0_ >= T(0.0), -alpha, alpha);
    s_.overshoot_alpha = IfElse(active, MaxOf(s_.overshoot_alpha, against), s_.overshoot_alpha);
    s_.max_abs_alpha = IfElse(active, MaxOf(s_.max_abs_alpha, AbsOf(alpha)), s_.max_abs_alpha);
    s_.peak_torque = IfElse(active, MaxOf(MaxOf(s_.peak_torque, AbsOf(T_L)), AbsOf(T_R)), s_.peak_torque);
    s_.t_end = IfElse(active, now, s_.t_end);
    prev_effort_ = T_L * T_L + T_R * T_R;
    prev_t_ = t;
    prev_u1_ = u1;
    prev_u2_ = u2;
    prev_TL_ = T_L;
    prev_TR_ = T_R;
    have_prev_ = true;
  }

  // A row's lanes whose motors could not give the torque asked (counted
  // before the row's Observe).
  void CountVoltageLimit(const M& lanes) { Add(lanes, &s_.voltage_limit, T(1.0)); }

  const MetricSumsT<T>& sums() const { return s_; }
  double duration() const { return duration_; }

 private:
  static void Add(const M& active, T* sum, const T& x) { *sum = IfElse(active, *sum + x, *sum); }

  double duration_, Ts_;
  T limit_;
  M has_limit_;
  T band_[kNumSignals];
  MetricSumsT<T> s_;
  bool have_prev_ = false;
  T prev_z_[kNumSignals];
  double prev_t_ = 0;
  T alpha0_, prev_u1_, prev_u2_, prev_TL_, prev_TR_, prev_effort_;
};

}  // namespace twbmr
