#include "apps/job_gains.h"

#include <iostream>

#include "base/input_error.h"
#include "io/job_reader.h"

namespace twbmr {

Gains ResolveGains(Job* job, const std::string& gains_file) {
  if (!gains_file.empty()) return LoadGainsFile(gains_file, job);
  if (!job->gains) throw InputError(job->file + ": gains: missing; give them in the job or with --gains FILE");
  return *job->gains;
}

void PrintJobWarnings(const Job& job) {
  for (const std::string& w : job.warnings) std::cerr << "twbmr: warning: " << w << "\n";
}

void AddIdentifiedOption(CLI::App* sub, std::string* file) {
  sub->add_option("--identified", *file,
                  "An identification result: its plant becomes the nominal one and its estimates the "
                  "uncertainty.identified distribution (robust costs and robustness draw from it)");
}

void RequireScenarios(const Job& job) {
  if (job.scenarios.empty()) {
    throw InputError(job.file + ": scenarios: missing required key (only identify runs a job without scenarios)");
  }
}

const Scenario& SelectScenario(const Job& job, const std::string& name) {
  RequireScenarios(job);
  if (name.empty()) return job.scenarios.front();
  if (const Scenario* sc = job.FindScenario(name)) return *sc;
  std::string have;
  for (const Scenario& s : job.scenarios) have += (have.empty() ? "" : ", ") + s.name;
  throw InputError(job.file + ": --scenario: no scenario named '" + name + "' (the job has: " + have + ")");
}

}  // namespace twbmr
