#include "verify/nominal_runs.h"

#include <stdexcept>

namespace twbmr {

std::vector<RecordedRun> RecordNominalRuns(const Job& job, const Gains& gains, const std::vector<std::string>& scenarios) {
  std::vector<const Scenario*> chosen;
  for (const Scenario& sc : job.scenarios) {
    if (scenarios.empty()) chosen.push_back(&sc);
  }
  for (const std::string& name : scenarios) {
    const Scenario* sc = job.FindScenario(name);
    if (sc == nullptr) throw std::logic_error("RecordNominalRuns: no scenario '" + name + "'");
    chosen.push_back(sc);
  }
  std::vector<RecordedRun> runs;
  for (const Scenario* sc : chosen) {
    RunSummary summary;
    RecordedRun run{sc->name, RecordRun(job.plant, gains, *sc, &summary), {}};
    run.metrics = MetricsOfRows(run.rows, *sc, summary);
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace twbmr
