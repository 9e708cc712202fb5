// twbmr: tune and identify the hybrid backstepping + FTSMC controller of a
// two-wheeled balancing robot.
#include <functional>
#include <iostream>
#include <new>

#include <CLI/CLI.hpp>
#include <yaml-cpp/exceptions.h>

#include "apps/command.h"
#include "base/input_error.h"

namespace {

// Every exception ends here with a message and an exit status; nothing
// aborts. Bad input is 2; anything else is a failure of the run, 1.
int RunReportingErrors(const std::function<int()>& run) {
  try {
    return run();
  } catch (const twbmr::InputError& e) {
    std::cerr << "twbmr: error: " << e.what() << "\n";
    return 2;
  } catch (const YAML::Exception& e) {
    std::cerr << "twbmr: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "twbmr: error: out of memory (the job asks for more than this machine has)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "twbmr: error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "twbmr: error: an unknown error stopped the run\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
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
  };
  std::vector<std::function<int()>> runners;
  for (const auto& add : table) runners.push_back(add(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage errors share the bad-input status
  }
  // Subcommands are listed in registration order, the order of runners.
  const std::vector<CLI::App*> subcommands = app.get_subcommands({});
  for (std::size_t i = 0; i < subcommands.size(); ++i) {
    if (subcommands[i]->parsed()) {
      return RunReportingErrors(runners[i]);
    }
  }
  return 2;
}
