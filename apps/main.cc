// twbmr: tune and identify the hybrid backstepping + FTSMC controller of a
// two-wheeled balancing robot.
#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/exceptions.h>

#include "apps/command.h"
#include "base/input_error.h"
#include "base/interrupt.h"
#include "base/spelling.h"
#include "batch/processes.h"

namespace {

// The commands whose work an MPI job spreads over its ranks.
const std::vector<std::string> kMpiCommands = {"tune", "sweep", "robustness", "bench"};

// The error's message and status. In an MPI job of several ranks the others
// may be waiting for this one in a collective, so the job ends (MPI_Abort,
// with this status). Most errors are every rank's (they read the same
// input): rank 0 says it and ends the job at once; another rank waits a
// moment for that, and only when the job is still running (the error is its
// own) says it, naming itself, and ends the job.
int Fail(const std::string& message, int status) {
  using twbmr::ProcessCount;
  if (ProcessCount() > 1 && !twbmr::IsRootProcess()) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    std::cerr << "twbmr: error on rank " << twbmr::ProcessRank() << " of " << ProcessCount() << ": " << message << "\n"
              << std::flush;
    twbmr::AbortAllProcesses(status);
  }
  std::cerr << "twbmr: error: " << message << "\n" << std::flush;
  if (ProcessCount() > 1) twbmr::AbortAllProcesses(status);
  return status;
}

// Every exception ends here with a message and an exit status; nothing
// aborts. Bad input is 2; anything else is a failure of the run, 1.
int RunReportingErrors(const std::function<int()>& run) {
  try {
    return run();
  } catch (const twbmr::RunInterrupted&) {
    // Every file is written whole or not at all: what was written stands.
    return Fail("interrupted; the files written before the signal stand, none is half-written",
                twbmr::InterruptExitStatus());
  } catch (const twbmr::InputError& e) {
    return Fail(e.what(), 2);
  } catch (const YAML::Exception& e) {
    return Fail(e.what(), 2);
  } catch (const std::bad_alloc&) {
    return Fail("out of memory (the job asks for more than this machine has)", 2);
  } catch (const std::exception& e) {
    return Fail(e.what(), 1);
  } catch (...) {
    return Fail("an unknown error stopped the run", 1);
  }
}

// "unknown command 'simualte'; did you mean 'simulate'?", or the list of
// commands when none is near; empty when word names a command.
std::string UnknownCommand(CLI::App& app, const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), word) != names.end()) return "";
  const std::string nearest = twbmr::NearestWord(word, names);
  if (!nearest.empty()) return "unknown command '" + word + "'; did you mean '" + nearest + "'?";
  return fmt::format("unknown command '{}' (the commands: {})", word, fmt::join(names, ", "));
}

// "tune: unknown option '--treads'; did you mean '--threads'?" for the
// first --name among args that `command` does not take, or the options it
// takes when none is near; empty when every --name is known. A misspelt
// option deserves the hint a misspelt command gets.
std::string UnknownOption(const CLI::App& command, const std::vector<std::string>& args, const std::string& who,
                          const std::string& where) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  for (const std::string& arg : args) {
    if (arg.rfind("--", 0) != 0 || arg == "--") continue;
    const std::string word = arg.substr(0, arg.find('='));
    if (std::find(names.begin(), names.end(), word) != names.end()) continue;
    const std::string nearest = twbmr::NearestWord(word, names);
    if (!nearest.empty()) return fmt::format("{}unknown option '{}'{}; did you mean '{}'?", who, word, where, nearest);
    return fmt::format("{}unknown option '{}'{} (the options: {})", who, word, where, fmt::join(names, ", "));
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  const twbmr::ProcessSession processes(&argc, &argv);
  CLI::App app{"twbmr: simulate, tune, identify and check the hybrid backstepping + FTSMC controller "
               "of a two-wheeled balancing mobile robot"};
  app.require_subcommand(1);
  const std::vector<twbmr::CommandFactory> table = {
      twbmr::AddSimulateCommand,
      twbmr::AddBenchCommand,
      twbmr::AddTuneCommand,
      twbmr::AddCheckCommand,
      twbmr::AddReportCommand,
      twbmr::AddLogCommand,
      twbmr::AddIdentifyCommand,
      twbmr::AddSweepCommand,
      twbmr::AddPolesCommand,
      twbmr::AddRobustnessCommand,
      twbmr::AddExportCommand,
      twbmr::AddTemplateCommand,
      twbmr::AddCompareCommand,
  };
  std::vector<std::function<int()>> runners;
  for (const auto& add : table) runners.push_back(add(app));
  app.set_version_flag("--version", std::string("twbmr ") + TWBMR_VERSION);
  // Before CLI11 parses: its messages for these ("A subcommand is required",
  // "The following argument was not expected") name no nearer word.
  std::string unknown;
  if (argc > 1 && argv[1][0] != '-') {
    unknown = UnknownCommand(app, argv[1]);
    if (unknown.empty()) {
      unknown = UnknownOption(*app.get_subcommand(argv[1]), std::vector<std::string>(argv + 2, argv + argc),
                              std::string(argv[1]) + ": ", "");
    }
  } else if (argc > 1) {
    unknown = UnknownOption(app, {argv[1]}, "", " before the command");
  }
  if (!unknown.empty()) {
    if (twbmr::IsRootProcess()) std::cerr << "twbmr: error: " << unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, as every other error: usage errors share the bad-input status.
    if (twbmr::IsRootProcess()) std::cerr << "twbmr: error: " << e.what() << " (--help lists the options)\n";
    return 2;
  }
  // Subcommands are listed in registration order, the order of runners.
  const std::vector<CLI::App*> subcommands = app.get_subcommands({});
  for (std::size_t i = 0; i < subcommands.size(); ++i) {
    if (!subcommands[i]->parsed()) continue;
    const std::string name = subcommands[i]->get_name();
    if (twbmr::ProcessCount() > 1 && std::find(kMpiCommands.begin(), kMpiCommands.end(), name) == kMpiCommands.end()) {
      return Fail("'" + name + "' runs in one process; of the commands only tune, sweep, robustness (and bench "
                  "--batches) spread over MPI ranks (run it without mpirun)", 2);
    }
    // SIGINT/SIGTERM raise a flag that every long loop and every run looks
    // at (a run throws RunInterrupted): each command stops within a fraction
    // of a second and leaves no temporary file.
    twbmr::InstallInterruptHandlers();
    return RunReportingErrors(runners[i]);
  }
  return 2;
}
