#include "io/job_selection.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/input_error.h"
#include "io/job_reader.h"

namespace twbmr {

Gains ResolveGains(Job* job, const std::string& gains_file) {
  if (!gains_file.empty()) return LoadGainsFile(gains_file, job);
  if (!job->gains) throw InputError(job->file + ": gains: missing; give them in the job or with --gains FILE");
  return *job->gains;
}

void RequireScenarios(const Job& job) {
  if (job.scenarios.empty()) {
    throw InputError(job.file + ": scenarios: missing required key (only identify runs a job without scenarios)");
  }
}

const Scenario& SelectScenario(const Job& job, const std::string& name, const std::string& asked_by) {
  RequireScenarios(job);
  if (name.empty()) return job.scenarios.front();
  if (const Scenario* sc = job.FindScenario(name)) return *sc;
  std::vector<std::string> have;
  for (const Scenario& s : job.scenarios) have.push_back(s.name);
  throw InputError(fmt::format("{}: {}: no scenario named '{}' (the job has: {})", job.file, asked_by, name,
                               fmt::join(have, ", ")));
}

const StageSpec* FindStage(const Job& job, const std::string& name) {
  if (!job.tuning) return nullptr;
  for (const StageSpec& s : job.tuning->stages) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string StageNames(const Job& job) {
  std::vector<std::string> have;
  if (job.tuning) {
    for (const StageSpec& s : job.tuning->stages) have.push_back(s.name);
  }
  return have.empty() ? "none" : fmt::format("{}", fmt::join(have, ", "));
}

const StageSpec& SelectStage(const Job& job, const std::string& name, const std::string& asked_by) {
  if (!job.tuning) throw InputError(job.file + ": tuning: missing; the job has no stage to run");
  if (const StageSpec* s = FindStage(job, name)) return *s;
  throw InputError(fmt::format("{}: {}: no tuning stage named '{}' (the job has: {})", job.file, asked_by, name,
                               StageNames(job)));
}

}  // namespace twbmr
