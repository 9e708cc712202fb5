// twbmr simulate JOB [--gains FILE] [--scenario NAME] [--out FILE.csv]
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "report/metrics_table.h"
#include "io/atomic_file.h"
#include "io/deployed_controller.h"
#include "io/job_reader.h"
#include "io/run_csv.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

struct SimulateOptions {
  std::string job;
  std::string plant;
  std::string identified;
  std::string gains;
  std::string scenario;
  std::string out;
};

// What happened, first: a run that failed says how and when.
std::string OutcomeLine(const RunSummary& s) {
  switch (s.outcome) {
    case Outcome::kFell: return fmt::format("THE ROBOT FELL at t = {} s (|alpha| reached pi/2)", s.t_end);
    case Outcome::kNonFinite: return fmt::format("the run BROKE DOWN at t = {} s (a state or torque was not finite)", s.t_end);
    case Outcome::kSingular: return fmt::format("the control law was SINGULAR at t = {} s", s.t_end);
    default: return fmt::format("{} at t = {} s", OutcomeName(s.outcome), s.t_end);
  }
}

// The CSV goes out in pieces of this size as the run goes: memory stays flat
// however long the run.
constexpr std::size_t kCsvChunk = 1 << 20;

int RunSimulate(const SimulateOptions& o) {
  Job job = LoadJobForGainFile(o.job, o.plant, o.identified, o.gains);
  PrintJobWarnings(job);
  const Gains gains = ResolveGains(&job, o.gains);
  const Scenario& sc = SelectScenario(job, o.scenario);
  std::unique_ptr<AtomicFile> csv;
  std::string pending;
  if (!o.out.empty()) {
    csv = std::make_unique<AtomicFile>(o.out);
    pending = RunCsvHeader();
  }
  MetricsAccumulator metrics(sc);
  const RunSummary summary = Simulate(job.plant, gains, sc, [&](const Sample& row) {
    metrics.Observe(row);
    if (!csv) return true;
    AppendRunCsvLine(row, &pending);
    if (pending.size() >= kCsvChunk) {
      csv->Append(pending);
      pending.clear();
    }
    return true;
  });
  if (csv) {
    csv->Append(pending);
    csv->Commit();
  }
  const RunMetrics m = metrics.Current(&summary);
  std::cout << "scenario " << sc.name << ": " << OutcomeLine(summary) << ", " << summary.rows << " rows"
            << (o.out.empty() ? "" : " written to " + o.out) << "\n";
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
  AddIdentifiedOption(sub, &o->identified);
  sub->add_option("--scenario", o->scenario, "Scenario name; default: the job's first");
  sub->add_option("--out", o->out, "Write the run's CSV here");
  return [o] { return RunSimulate(*o); };
}

}  // namespace twbmr
