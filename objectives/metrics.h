// Run metrics of docs/model.md §7, accumulated row by row so that a partial run already
// gives lower bounds of its final values (pruning in the tuner relies on it).
#pragma once

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/simulator.h"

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

struct SignalMetrics {
  double iae = 0;     // int |z| dt
  double ise = 0;     // int z^2 dt
  double itae = 0;    // int t |z| dt
  double settle = 0;  // s, last time |z| > band (0 when never)
};

struct RunMetrics {
  Outcome outcome = Outcome::kCompleted;
  double duration = 0;      // s, the scenario's
  double t_end = 0;         // s, last row; when it fell for a failed run
  SignalMetrics signal[kNumSignals];
  double settle_all = 0;    // s, max of the five settling times
  double overshoot_alpha = 0;  // rad, swing of alpha past 0 against the sign of alpha(0)
  double max_abs_alpha = 0;    // rad
  double effort = 0;        // N^2 m^2 s, int (T_L^2 + T_R^2) dt
  double peak_torque = 0;   // N m, max |T_L|, |T_R|
  double chatter_u1 = 0;    // N m/s, sum |u1[k] - u1[k-1]| / T
  double chatter_u2 = 0;
  // The same over the run's second half, [T/2, T] (the pairs of samples from
  // t_{k-1} >= T/2 on, divided by T/2): the steady state, without the
  // reaching transient a whole-run figure mixes in.
  double chatter_u1_late = 0;
  double chatter_u2_late = 0;
  double saturation = 0;    // fraction of the samples at which either wheel's command is at torque_limit

};

// The paper's balancing criterion: x error, v and alpha all in their bands
// by this time (the latest of their settling times).
inline double BalanceSettle(const RunMetrics& m) {
  return std::max({m.signal[kSigEx].settle, m.signal[kSigV].settle, m.signal[kSigAlpha].settle});
}

// Names and values of the scalar metrics, for cost terms, tables and files.
std::vector<std::string> MetricNames();
// The metric of that name, or NaN for an unknown name.
double MetricByName(const RunMetrics& m, const std::string& name);
bool IsMetricName(const std::string& name);

// A settling time that never came: the run failed, or the signal was still
// outside its band at the last sample.
inline bool NeverSettled(const RunMetrics& m, double settle) { return Failed(m.outcome) || settle >= m.t_end; }

// The metric as files and tables report it: a settling time that never
// came is +inf ("never"). Costs keep MetricByName's finite value, the run's
// length, which still ranks such sets against each other.
double ReportedMetric(const RunMetrics& m, const std::string& name);

// Integrals use the left rectangle rule over the samples (the zero-order-hold
// integral of the sampled signal over [0, T]).
class MetricsAccumulator {
 public:
  MetricsAccumulator(const Scenario& sc, const Bands& bands = {});

  void Observe(const Sample& row);
  // The metrics so far; after the last row, the run's metrics.
  RunMetrics Current(const RunSummary* summary = nullptr) const;

 private:
  double duration_, Ts_;
  std::optional<double> torque_limit_;
  Bands bands_;
  RunMetrics m_;
  bool have_prev_ = false;
  double prev_z_[kNumSignals] = {};
  double prev_t_ = 0, prev_u1_ = 0, prev_u2_ = 0, prev_effort_ = 0;
  double alpha0_ = 0;
  double chatter1_sum_ = 0, chatter2_sum_ = 0;
  double late1_sum_ = 0, late2_sum_ = 0;
  int rows_ = 0, saturated_ = 0;
};

// Simulates and returns the metrics (no rows kept).
RunMetrics EvaluateScenario(const PlantParams& nominal, const Gains& gains, const Scenario& sc,
                            const Bands& bands = {});

// The metrics of recorded rows (the same as EvaluateScenario's).
RunMetrics MetricsOfRows(const std::vector<Sample>& rows, const Scenario& sc, const RunSummary& summary);

}  // namespace twbmr
