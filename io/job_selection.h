// What a command picks out of a job: which gains, which scenario, which
// tuning stage, each with an InputError that lists what the job has.
#pragma once

#include <string>

#include "job/job.h"

namespace twbmr {

// The gains of the gain file when given (its controller options applied to
// the job), else the job's; InputError if neither.
Gains ResolveGains(Job* job, const std::string& gains_file);

// InputError unless the job has scenarios (a job for identify may have none).
void RequireScenarios(const Job& job);

// The named scenario, or the first when name is empty. `asked_by` names what
// asked in the message ("--scenario").
const Scenario& SelectScenario(const Job& job, const std::string& name, const std::string& asked_by = "--scenario");

// The named tuning stage, or nullptr.
const StageSpec* FindStage(const Job& job, const std::string& name);
// The job's stage names, "a, b" ("none" without tuning), for messages.
std::string StageNames(const Job& job);
// The named stage; InputError "FILE: ASKED_BY: no tuning stage named ..." if none.
const StageSpec& SelectStage(const Job& job, const std::string& name, const std::string& asked_by = "--stage");

}  // namespace twbmr
