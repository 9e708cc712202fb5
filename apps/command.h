// The twbmr command line is a table of subcommands, each in a file of its own:
// parse -> load and validate -> run -> write.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/lanes.h"

namespace twbmr {

// Registers a subcommand on app and returns what runs it (exit status).
using CommandFactory = std::function<std::function<int()>(CLI::App& app)>;

std::function<int()> AddSimulateCommand(CLI::App& app);
std::function<int()> AddBenchCommand(CLI::App& app);
std::function<int()> AddTuneCommand(CLI::App& app);
std::function<int()> AddCheckCommand(CLI::App& app);
std::function<int()> AddReportCommand(CLI::App& app);
std::function<int()> AddLogCommand(CLI::App& app);
std::function<int()> AddIdentifyCommand(CLI::App& app);
std::function<int()> AddSweepCommand(CLI::App& app);
std::function<int()> AddPolesCommand(CLI::App& app);
std::function<int()> AddRobustnessCommand(CLI::App& app);
std::function<int()> AddExportCommand(CLI::App& app);
std::function<int()> AddTemplateCommand(CLI::App& app);
std::function<int()> AddCompareCommand(CLI::App& app);

// More threads than this is a mistake, not a machine: OpenMP fails to create
// them (or the run thrashes) long before.
inline constexpr int kMaxThreads = 256;

inline CLI::Option* AddThreadsOption(CLI::App* sub, int* threads, const std::string& help) {
  return sub->add_option("--threads", *threads, help)->check(CLI::Range(0, kMaxThreads));
}

// --lanes N: runs per vector of a batched evaluation (core/lanes.h), 1 to the
// machine's width; 0 (the default) is the width. Results do not depend on it.
inline CLI::Option* AddLanesOption(CLI::App* sub, int* lanes) {
  return sub->add_option("--lanes", *lanes,
                         "Runs per vector, 1 to " + std::to_string(MachineLanes()) + " on this machine (" +
                             LaneInstructionSet() + "); default: all (the result does not depend on it)")
      ->check(CLI::Range(1, MachineLanes()));
}

}  // namespace twbmr
