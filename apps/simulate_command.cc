// twbmr simulate JOB [--gains FILE] [--scenario NAME] [--out FILE.csv]
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "report/metrics_table.h"
#include "io/atomic_file.h"
#include "io/job_reader.h"
#include "io/run_csv.h"

namespace twbmr {
namespace {

struct SimulateOptions {
  std::string job;
  std::string plant;
  std::string gains;
  std::string scenario;
  std::string out;
};

int RunSimulate(const SimulateOptions& o) {
  Job job = LoadJob(o.job, o.plant);
  const Gains gains = ResolveGains(&job, o.gains);
  const Scenario& sc = SelectScenario(job, o.scenario);
  RunSummary summary;
  const std::vector<Sample> rows = RecordRun(job.plant, gains, sc, &summary);
  if (!o.out.empty()) WriteFileAtomically(o.out, FormatRunCsv(rows));

  const RunMetrics m = MetricsOfRows(rows, sc, summary);
  std::cout << "scenario " << sc.name << ": " << OutcomeName(summary.outcome) << " at t = " << summary.t_end
            << " s, " << summary.rows << " rows" << (o.out.empty() ? "" : " written to " + o.out) << "\n";
  std::cout << FormatMetricsTable({sc.name}, {m});
  return 0;
}

}  // namespace

std::function<int()> AddSimulateCommand(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Run one scenario, write its CSV and print its metrics");
  sub->add_option("JOB", o->job, "Job file (YAML)")->required();
  sub->add_option("--plant", o->plant, "Nominal plant from this file's plant: mapping (e.g. twbmr identify's result)");
  sub->add_option("--gains", o->gains, "Gain set file (YAML with a gains: mapping); default: the job's gains");
  sub->add_option("--scenario", o->scenario, "Scenario name; default: the job's first");
  sub->add_option("--out", o->out, "Write the run's CSV here");
  return [o] { return RunSimulate(*o); };
}

}  // namespace twbmr
