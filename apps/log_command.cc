// twbmr log JOB [--gains FILE] [--scenario NAME] [--seed S] --out FILE.csv
// A synthetic, noisy closed-loop log to identify from (the job's `log:` section).
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "apps/job_gains.h"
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
  long seed = -1;
};

int RunLog(const LogOptions& o) {
  Job job = LoadJob(o.job);
  LogSpec spec = job.log.value_or(LogSpec{});
  if (!o.scenario.empty()) spec.scenario = o.scenario;
  if (o.seed >= 0) spec.seed = static_cast<unsigned long>(o.seed);
  const Gains gains = ResolveGains(&job, o.gains);
  const Scenario& sc = SelectScenario(job, spec.scenario);
  const LogData log = MakeSyntheticLog(job.plant, gains, sc, spec);
  WriteFileAtomically(o.out, FormatLogCsv(log));
  std::cout << "scenario " << sc.name << ": " << log.size() << " samples, noise seed " << spec.seed
            << ", written to " << o.out << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddLogCommand(CLI::App& app) {
  auto o = std::make_shared<LogOptions>();
  CLI::App* sub = app.add_subcommand("log", "Write a synthetic noisy closed-loop log of a scenario (for identify)");
  sub->add_option("JOB", o->job, "Job file (YAML); its log: section sets the scenario, noise and seed")->required();
  sub->add_option("--gains", o->gains, "Gain set file; default: the job's gains");
  sub->add_option("--scenario", o->scenario, "Scenario to log; default: log.scenario, else the job's first");
  sub->add_option("--seed", o->seed, "Noise seed; default: log.seed");
  sub->add_option("--out", o->out, "Write the log here (CSV)")->required();
  return [o] { return RunLog(*o); };
}

}  // namespace twbmr
