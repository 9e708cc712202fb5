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
