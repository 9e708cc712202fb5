#include "core/simulator.h"

namespace twbmr {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted: return "completed";
    case Outcome::kFell: return "fell";
    case Outcome::kNonFinite: return "non_finite";
    case Outcome::kSingular: return "singular";
    case Outcome::kStopped: return "stopped";
  }
  return "unknown";
}

Sample SampleOf(const LaneRows& rows, int i, bool with_sensors) {
  Sample row;
  row.k = rows.k;
  row.t = rows.t;
  row.ref = rows.ref;
  for (int c = 0; c < kStateSize; ++c) {
    row.s[c] = rows.s[c][i];
    row.seen[c] = with_sensors ? rows.seen[c][i] : 0.0;
  }
  row.wheel_L = rows.wheel_L[i];
  row.wheel_R = rows.wheel_R[i];
  row.voltage_limited = rows.voltage_limited[i] != 0;
  ControlOutput& u = row.control;
  u.u1 = rows.u1[i];
  u.u2 = rows.u2[i];
  u.T_L = rows.T_L[i];
  u.T_R = rows.T_R[i];
  u.e_x = rows.e_x[i];
  u.e_y = rows.e_y[i];
  u.e_beta = rows.e_beta[i];
  u.V_r = rows.V_r[i];
  u.beta_dot_r = rows.beta_dot_r[i];
  u.S = rows.S[i];
  u.S_beta = rows.S_beta[i];
  u.singular = rows.singular[i] != 0;
  return row;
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

}  // namespace twbmr
