// twbmr log JOB [--gains FILE] [--scenario NAME] [--seed S] [--jitter S] [--columns-of JOB] --out FILE.csv
// A synthetic closed-loop log to identify from (the job's `log:` section),
// written as a robot writes it where the scenario has sensors and an actuator.
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/job_reader.h"
#include "io/log_csv.h"
#include "identify/synthetic_log.h"

namespace twbmr {
namespace {

struct LogOptions {
  std::string job;
  std::string gains;
  std::string scenario;
  std::string out;
  std::string columns_of;
  long seed = -1;
  double jitter = -1;
};

int RunLog(const LogOptions& o) {
  Job job = LoadJob(o.job);
  LogSpec spec = job.log.value_or(LogSpec{});
  if (!o.scenario.empty()) spec.scenario = o.scenario;
  if (o.seed >= 0) spec.seed = static_cast<unsigned long>(o.seed);
  if (o.jitter >= 0) spec.jitter = o.jitter;
  if (!o.columns_of.empty()) {
    const Job reader = LoadJob(o.columns_of);
    if (!reader.identify || reader.identify->layout.where.empty()) {
      throw InputError(o.columns_of + ": identify.columns: missing; --columns-of takes a job that names a log's columns");
    }
    spec.layout = reader.identify->layout;
  }
  const Gains gains = ResolveGains(&job, o.gains);
  const Scenario& sc = SelectScenario(job, spec.scenario);
  const LogData log = MakeSyntheticLog(job.plant, gains, sc, spec);
  WriteFileAtomically(o.out, FormatLogCsv(log, spec.layout));
  std::cout << "scenario " << sc.name << ": " << log.size() << " samples, seed " << spec.seed << ", written to " << o.out
            << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddLogCommand(CLI::App& app) {
  auto o = std::make_shared<LogOptions>();
  CLI::App* sub = app.add_subcommand("log", "Write a synthetic noisy closed-loop log of a scenario (for identify)");
  sub->add_option("JOB", o->job, "Job file (YAML); its log: section sets the scenario, noise and seed")->required();
  sub->add_option("--gains", o->gains, "Gain set file; default: the job's gains");
  sub->add_option("--scenario", o->scenario, "Scenario to log; default: log.scenario, else the job's first");
  sub->add_option("--seed", o->seed, "Noise and jitter seed; default: log.seed");
  sub->add_option("--jitter", o->jitter, "Jitter of the sample clock, s (each sample time within +- this); default: log.jitter");
  sub->add_option("--columns-of", o->columns_of, "Write the columns and units that this job's identify.columns reads");
  sub->add_option("--out", o->out, "Write the log here (CSV)")->required();
  return [o] { return RunLog(*o); };
}

}  // namespace twbmr
