#include "tuner/run_csv.h"

#include <iterator>

#include <fmt/format.h>

namespace twbmr {

std::string FormatRunCsv(const std::vector<Sample>& rows) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{}\n", kRunCsvHeader);
  for (const Sample& r : rows) {
    const ControlOutput& c = r.control;
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.t, r.s[kX], r.s[kY],
                   r.s[kBeta], r.s[kAlpha], r.s[kV], r.s[kAlphaDot], r.s[kBetaDot], c.u1, c.u2, c.T_L, c.T_R, c.e_x,
                   c.e_y, c.e_beta, r.ref.x_d, r.ref.y_d, r.ref.beta_d);
  }
  return fmt::to_string(out);
}

std::vector<Sample> RecordRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc, RunSummary* summary) {
  std::vector<Sample> rows;
  rows.reserve(static_cast<std::size_t>(SampleCount(sc.duration, sc.controller.Ts)));
  const RunSummary s = Simulate(nominal, gains, sc, [&](const Sample& row) {
    rows.push_back(row);
    return true;
  });
  if (summary) *summary = s;
  return rows;
}

RunMetrics MetricsOfRows(const std::vector<Sample>& rows, const Scenario& sc, const RunSummary& summary) {
  MetricsAccumulator acc(sc.duration, sc.controller.Ts);
  for (const Sample& r : rows) acc.Observe(r);
  return acc.Current(&summary);
}

}  // namespace twbmr
