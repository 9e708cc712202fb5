// twbmr export GAINS --format ros2|json|cpp [--job JOB] [--plant FILE] [--node NAME] [--out FILE]
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/file_hash.h"
#include "io/gain_export.h"
#include "io/job_reader.h"

namespace twbmr {
namespace {

struct ExportOptions {
  std::string gains;
  std::string format;
  std::string job;
  std::string plant;
  std::string node = "twbmr_controller";
  std::string out;
};

// The job the options come from: --job, else the one the gain file names,
// which must still be the file the set was tuned on.
std::string JobOf(const ExportOptions& o, const GainFile& set) {
  if (!o.job.empty()) return o.job;
  if (set.job.empty()) {
    throw InputError(o.gains + ": job: missing; pass --job JOB for the controller options and the plant");
  }
  if (!std::filesystem::exists(set.job)) {
    throw InputError(o.gains + ": job: '" + set.job + "' not found from here; pass --job JOB");
  }
  if (!set.job_hash.empty() && HashFile(set.job) != set.job_hash) {
    throw InputError(o.gains + ": job_hash: " + set.job + " has changed since the set was tuned (" + set.job_hash +
                     ", now " + HashFile(set.job) + "); pass --job JOB to export with it anyway");
  }
  return set.job;
}

DeployedController Deploy(const ExportOptions& o) {
  DeployedController c;
  c.set = ReadGainFile(o.gains);
  c.job_file = JobOf(o, c.set);
  Job job = LoadJob(c.job_file, o.plant);
  ApplyGainFileOptions(c.set, &job);
  c.controller = job.controller;
  c.job_hash = HashFile(c.job_file);
  // The model the set was tuned on (an identified plant, say) unless --plant.
  c.plant = o.plant.empty() && c.set.plant ? *c.set.plant : job.plant;
  return c;
}

int RunExport(const ExportOptions& o) {
  ExportFormat format{};
  if (!ParseExportFormat(o.format, &format)) {
    throw InputError("--format: expected ros2, json or cpp, got '" + o.format + "'");
  }
  const std::string problem = ExportNameProblem(o.node);
  if (!problem.empty()) {
    throw InputError("--node: '" + o.node + "' " + problem + "; it names the ROS 2 node and the header's namespace");
  }
  const std::string text = FormatExport(Deploy(o), format, o.node);
  if (o.out.empty() || o.out == "-") {
    std::cout << text;
  } else {
    WriteFileAtomically(o.out, text);
    std::cerr << "exported " << o.gains << " as " << o.format << " to " << o.out << "\n";
  }
  return 0;
}

}  // namespace

std::function<int()> AddExportCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand("export", "Write a gain set as ROS 2 parameters, JSON or a C++ header");
  sub->add_option("GAINS", o->gains, "Gain set file (YAML), e.g. reports/robot/gains.yaml")->required();
  sub->add_option("--format", o->format, "ros2 | json | cpp")->required();
  sub->add_option("--job", o->job, "Job whose controller options to export; default: the one the gain file names");
  sub->add_option("--plant", o->plant,
                  "Nominal plant from this file's plant: mapping; default: the plant the set was tuned on");
  sub->add_option("--node", o->node, "ROS 2 node name, also the header's namespace (default twbmr_controller)");
  sub->add_option("--out", o->out, "Write here (default, and -: standard output)");
  return [o] { return RunExport(*o); };
}

}  // namespace twbmr
