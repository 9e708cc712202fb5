// Choices every command makes the same way: which gains, which scenario.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "io/job.h"

namespace twbmr {

// The gains of --gains FILE when given (its controller: options applied to
// the job), else the job's; InputError if neither.
Gains ResolveGains(Job* job, const std::string& gains_file);

// InputError unless the job has scenarios (a job for identify may have none).
void RequireScenarios(const Job& job);

// --identified FILE, as tune and robustness take it (LoadJob's identified_file).
void AddIdentifiedOption(CLI::App* sub, std::string* file);

// The job's warnings on stderr, one "twbmr: warning: ..." line each.
void PrintJobWarnings(const Job& job);

// The named scenario, or the first when name is empty; InputError if unknown.
const Scenario& SelectScenario(const Job& job, const std::string& name);

}  // namespace twbmr
