// Options and messages every command shares about its job.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "job/job.h"
#include "io/job_selection.h"

namespace twbmr {

// --identified FILE, as tune and robustness take it (LoadJob's identified_file).
void AddIdentifiedOption(CLI::App* sub, std::string* file);

// The job's warnings on stderr, one "twbmr: warning: ..." line each.
void PrintJobWarnings(const Job& job);

}  // namespace twbmr
