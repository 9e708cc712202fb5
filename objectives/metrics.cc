#include "objectives/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lanes.h"

namespace twbmr {
namespace {

struct MetricField {
  std::string name;
  const char* unit;
  bool quoted;
  int signal;                          // the Signal, or -1 for a run metric
  double SignalMetrics::*of_signal;  // where signal >= 0
  double RunMetrics::*of_run;        // where signal < 0

  double Of(const RunMetrics& m) const { return signal >= 0 ? m.signal[signal].*of_signal : m.*of_run; }
};

// The public names, in the order of ForEachMetric: what files list.
const std::vector<MetricField>& MetricTable() {
  static const std::vector<MetricField> table = [] {
    std::vector<MetricField> t;
    for (int i = 0; i < kNumSignals; ++i) {
      const std::string signal = kSignalNames[i];
#define TWBMR_SIGNAL_FIELD(name, unit, finish, quoted) \
  t.push_back({#name "_" + signal, unit, quoted, i, &SignalMetrics::name, nullptr});
      TWBMR_SIGNAL_METRICS(TWBMR_SIGNAL_FIELD)
#undef TWBMR_SIGNAL_FIELD
    }
#define TWBMR_RUN_FIELD(name, unit, finish, quoted) t.push_back({#name, unit, quoted, -1, nullptr, &RunMetrics::name});
    TWBMR_RUN_METRICS(TWBMR_RUN_FIELD)
#undef TWBMR_RUN_FIELD
    return t;
  }();
  return table;
}

const MetricField* FieldNamed(const std::string& name) {
  for (const MetricField& f : MetricTable()) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> MetricNames() {
  std::vector<std::string> names;
  for (const MetricField& f : MetricTable()) names.push_back(f.name);
  return names;
}

std::vector<std::string> QuotedMetricNames() {
  std::vector<std::string> names;
  for (const MetricField& f : MetricTable()) {
    if (f.quoted) names.push_back(f.name);
  }
  return names;
}

double MetricByName(const RunMetrics& m, const std::string& name) {
  const MetricField* f = FieldNamed(name);
  return f ? f->Of(m) : std::nan("");
}

std::string MetricUnit(const std::string& name) {
  const MetricField* f = FieldNamed(name);
  if (!f) return "";
  const std::string unit = f->unit;
  const std::size_t z = unit.find('z');
  if (f->signal < 0 || z == std::string::npos) return unit;
  return unit.substr(0, z) + kSignalUnits[f->signal] + unit.substr(z + 1);
}

double ReportedMetric(const RunMetrics& m, const std::string& name) {
  const double value = MetricByName(m, name);
  const bool settling = name.rfind("settle_", 0) == 0;
  return settling && NeverSettled(m, value) ? std::numeric_limits<double>::infinity() : value;
}

bool IsMetricName(const std::string& name) { return FieldNamed(name) != nullptr; }

MetricsAccumulator::MetricsAccumulator(const Scenario& sc, const Bands& bands)
    : observer_(sc.duration, sc.controller.Ts, bands, sc.controller.torque_limit.value_or(0.0),
                sc.controller.torque_limit.has_value()) {}

void MetricsAccumulator::Observe(const Sample& row) {
  const ControlOutput& c = row.control;
  const double z[kNumSignals] = {c.e_x, c.e_y, c.e_beta, row.s[kAlpha], row.s[kV] - row.ref.V_d};
  observer_.CountVoltageLimit(row.voltage_limited);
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
