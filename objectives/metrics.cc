#include "objectives/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lanes.h"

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
    t.push_back({"chatter_TL_late", [](const RunMetrics& m) { return m.chatter_TL_late; }});
    t.push_back({"chatter_TR_late", [](const RunMetrics& m) { return m.chatter_TR_late; }});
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
    : observer_(sc.duration, sc.controller.Ts, bands, sc.controller.torque_limit.value_or(0.0),
                sc.controller.torque_limit.has_value()) {}

void MetricsAccumulator::Observe(const Sample& row) {
  const ControlOutput& c = row.control;
  const double z[kNumSignals] = {c.e_x, c.e_y, c.e_beta, row.s[kAlpha], row.s[kV] - row.ref.V_d};
  observer_.Observe(row.t, z, row.s[kAlpha], c.u1, c.u2, c.T_L, c.T_R, true);
}

RunMetrics MetricsAccumulator::Current(const RunSummary* summary) const {
  return FinishMetrics(observer_.sums(), observer_.duration(), summary ? summary->outcome : Outcome::kCompleted);
}

RunMetrics EvaluateScenario(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const Bands& bands) {
  // The metrics accumulated in the lanes' loop, without handing out rows.
  return EvaluateInLanes(nominal, {LaneRun{&sc, &gains}}, bands).front();
}

RunMetrics MetricsOfRows(const std::vector<Sample>& rows, const Scenario& sc, const RunSummary& summary) {
  MetricsAccumulator acc(sc);
  for (const Sample& r : rows) acc.Observe(r);
  return acc.Current(&summary);
}

}  // namespace twbmr
