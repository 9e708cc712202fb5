#include "objectives/metrics.h"

#include <limits>

#include <algorithm>
#include <cmath>

namespace twbmr {
namespace {

struct MetricField {
  const char* name;
  double (*get)(const RunMetrics&);
};

// One table decides every metric's public name.
const std::vector<MetricField>& MetricTable() {
  static const std::vector<MetricField> table = [] {
    std::vector<MetricField> t;
#define TWBMR_SIGNAL_METRICS(I, N)                                                   \
  t.push_back({"iae_" N, [](const RunMetrics& m) { return m.signal[I].iae; }});       \
  t.push_back({"ise_" N, [](const RunMetrics& m) { return m.signal[I].ise; }});       \
  t.push_back({"itae_" N, [](const RunMetrics& m) { return m.signal[I].itae; }});     \
  t.push_back({"settle_" N, [](const RunMetrics& m) { return m.signal[I].settle; }});
    TWBMR_SIGNAL_METRICS(kSigEx, "e_x")
    TWBMR_SIGNAL_METRICS(kSigEy, "e_y")
    TWBMR_SIGNAL_METRICS(kSigEbeta, "e_beta")
    TWBMR_SIGNAL_METRICS(kSigAlpha, "alpha")
    TWBMR_SIGNAL_METRICS(kSigV, "v")
#undef TWBMR_SIGNAL_METRICS
    t.push_back({"settle_all", [](const RunMetrics& m) { return m.settle_all; }});
    t.push_back({"overshoot_alpha", [](const RunMetrics& m) { return m.overshoot_alpha; }});
    t.push_back({"max_abs_alpha", [](const RunMetrics& m) { return m.max_abs_alpha; }});
    t.push_back({"effort", [](const RunMetrics& m) { return m.effort; }});
    t.push_back({"peak_torque", [](const RunMetrics& m) { return m.peak_torque; }});
    t.push_back({"chatter_u1", [](const RunMetrics& m) { return m.chatter_u1; }});
    t.push_back({"chatter_u2", [](const RunMetrics& m) { return m.chatter_u2; }});
    t.push_back({"t_end", [](const RunMetrics& m) { return m.t_end; }});
    t.push_back({"chatter_u1_late", [](const RunMetrics& m) { return m.chatter_u1_late; }});
    t.push_back({"chatter_u2_late", [](const RunMetrics& m) { return m.chatter_u2_late; }});
    t.push_back({"saturation", [](const RunMetrics& m) { return m.saturation; }});
    return t;
  }();
  return table;
}

}  // namespace

std::vector<std::string> MetricNames() {
  std::vector<std::string> names;
  for (const MetricField& f : MetricTable()) names.emplace_back(f.name);
  return names;
}

double MetricByName(const RunMetrics& m, const std::string& name) {
  for (const MetricField& f : MetricTable()) {
    if (name == f.name) return f.get(m);
  }
  return std::nan("");
}

double ReportedMetric(const RunMetrics& m, const std::string& name) {
  const double value = MetricByName(m, name);
  const bool settling = name.rfind("settle_", 0) == 0;
  return settling && NeverSettled(m, value) ? std::numeric_limits<double>::infinity() : value;
}

bool IsMetricName(const std::string& name) {
  const auto& t = MetricTable();
  return std::any_of(t.begin(), t.end(), [&](const MetricField& f) { return name == f.name; });
}

MetricsAccumulator::MetricsAccumulator(const Scenario& sc, const Bands& bands)
    : duration_(sc.duration), Ts_(sc.controller.Ts), torque_limit_(sc.controller.torque_limit), bands_(bands) {
  m_.duration = duration_;
}

void MetricsAccumulator::Observe(const Sample& row) {
  const ControlOutput& c = row.control;
  const double z[kNumSignals] = {c.e_x, c.e_y, c.e_beta, row.s[kAlpha], row.s[kV] - row.ref.V_d};
  const double band[kNumSignals] = {bands_.position, bands_.position, bands_.angle, bands_.angle, bands_.speed};
  if (!have_prev_) alpha0_ = row.s[kAlpha];
  if (have_prev_) {
    // Left rectangle rule: the previous sample holds over [t_{k-1}, t_k).
    for (int i = 0; i < kNumSignals; ++i) {
      const double a = std::abs(prev_z_[i]);
      m_.signal[i].iae += a * Ts_;
      m_.signal[i].ise += a * a * Ts_;
      m_.signal[i].itae += prev_t_ * a * Ts_;
    }
    m_.effort += prev_effort_ * Ts_;
    chatter1_sum_ += std::abs(c.u1 - prev_u1_);
    chatter2_sum_ += std::abs(c.u2 - prev_u2_);
    if (prev_t_ >= 0.5 * duration_) {
      late1_sum_ += std::abs(c.u1 - prev_u1_);
      late2_sum_ += std::abs(c.u2 - prev_u2_);
    }
  }
  ++rows_;
  if (torque_limit_ && (std::abs(c.T_L) >= *torque_limit_ || std::abs(c.T_R) >= *torque_limit_)) ++saturated_;
  for (int i = 0; i < kNumSignals; ++i) {
    if (std::abs(z[i]) > band[i]) m_.signal[i].settle = row.t;
    prev_z_[i] = z[i];
  }
  const double alpha = row.s[kAlpha];
  const double against = alpha0_ >= 0 ? -alpha : alpha;
  m_.overshoot_alpha = std::max(m_.overshoot_alpha, against);
  m_.max_abs_alpha = std::max(m_.max_abs_alpha, std::abs(alpha));
  m_.peak_torque = std::max({m_.peak_torque, std::abs(c.T_L), std::abs(c.T_R)});
  prev_effort_ = c.T_L * c.T_L + c.T_R * c.T_R;
  prev_t_ = row.t;
  prev_u1_ = c.u1;
  prev_u2_ = c.u2;
  m_.t_end = row.t;
  have_prev_ = true;
}

RunMetrics MetricsAccumulator::Current(const RunSummary* summary) const {
  RunMetrics m = m_;
  if (summary) m.outcome = summary->outcome;
  m.settle_all = 0;
  for (const SignalMetrics& s : m.signal) m.settle_all = std::max(m.settle_all, s.settle);
  const double T = duration_ > 0 ? duration_ : 1.0;
  m.chatter_u1 = chatter1_sum_ / T;
  m.chatter_u2 = chatter2_sum_ / T;
  m.chatter_u1_late = late1_sum_ / (0.5 * T);
  m.chatter_u2_late = late2_sum_ / (0.5 * T);
  m.saturation = rows_ > 0 ? static_cast<double>(saturated_) / rows_ : 0.0;
  if (Failed(m.outcome)) {
    // A run that fell never settled.
    for (SignalMetrics& s : m.signal) s.settle = duration_;
    m.settle_all = duration_;
  }
  return m;
}

RunMetrics EvaluateScenario(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const Bands& bands) {
  MetricsAccumulator acc(sc, bands);
  const RunSummary summary = Simulate(nominal, gains, sc, [&](const Sample& row) {
    acc.Observe(row);
    return true;
  });
  return acc.Current(&summary);
}

RunMetrics MetricsOfRows(const std::vector<Sample>& rows, const Scenario& sc, const RunSummary& summary) {
  MetricsAccumulator acc(sc);
  for (const Sample& r : rows) acc.Observe(r);
  return acc.Current(&summary);
}

}  // namespace twbmr
