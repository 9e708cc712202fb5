// twbmr tune JOB [--out DIR] [--threads N] [--seed S]
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/metrics_table.h"
#include "tuner/atomic_file.h"
#include "tuner/interrupt.h"
#include "tuner/job_reader.h"
#include "tuner/report.h"
#include "tuner/result_files.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

struct TuneCommandOptions {
  std::string job;
  std::string plant;
  std::string out = "tune_out";
  int threads = 0;
  long seed = -1;
  bool quiet = false;
  bool no_report = false;
};

void MakeDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the output directory: " + ec.message());
}

int RunTune(const TuneCommandOptions& o) {
  const Job job = LoadJob(o.job, o.plant);
  if (!job.tuning) throw InputError(o.job + ": tuning: missing; the job has nothing to tune");
  if (!job.gains) throw InputError(o.job + ": gains: missing; tuning starts from the job's gains");
  MakeDirectory(o.out);
  TuneOptions options;
  options.threads = o.threads;
  options.seed = o.seed >= 0 ? static_cast<unsigned long>(o.seed) : job.tuning->seed;
  options.progress = !o.quiet;
  InstallInterruptHandlers();
  const TuneResult r = Tune(job, *job.tuning, options);

  if (!r.stabilising && !r.interrupted) {
    std::cerr << "twbmr: no stabilising gain set was found within the bounds of stage '" << r.stages.back().name
              << "': every evaluated set failed (fell, non-finite or singular); widen the bounds or change the start\n";
    return 1;
  }
  std::vector<RunMetrics> metrics;
  std::vector<std::string> names;
  for (const Scenario& sc : job.scenarios) {
    metrics.push_back(EvaluateScenario(job.plant, r.best, sc));
    names.push_back(sc.name);
  }
  const Provenance p{o.job, HashFile(o.job), options.seed, o.threads};
  WriteFileAtomically(o.out + "/gains.yaml", FormatGainsYaml(r, p, job, metrics));
  WriteFileAtomically(o.out + "/history.csv", FormatHistoryCsv(r));
  if (!o.no_report) WriteReport(job, r.best, {o.out, o.out + "/gains.yaml", o.out + "/history.csv"});
  std::cout << fmt::format("{} evaluations, final cost {:.6g}{}; wrote {}/gains.yaml and {}/history.csv\n",
                           r.evaluations, r.final_cost, r.interrupted ? " (interrupted)" : "", o.out, o.out);
  if (!o.quiet) std::cout << FormatMetricsTable(names, metrics);
  return r.interrupted ? InterruptExitStatus() : 0;
}

}  // namespace

std::function<int()> AddTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneCommandOptions>();
  CLI::App* sub = app.add_subcommand("tune", "Tune the gains as the job's tuning: stages describe");
  sub->add_option("JOB", o->job, "Job file (YAML) with a tuning: section")->required();
  sub->add_option("--plant", o->plant, "Nominal plant from this file's plant: mapping (e.g. twbmr identify's result)");
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  sub->add_option("--threads", o->threads, "Threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", o->seed, "Seed (default: the job's tuning.seed)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--quiet", o->quiet, "No progress and no metrics table");
  sub->add_flag("--no-report", o->no_report, "Skip report.md and its figures");
  return [o] { return RunTune(*o); };
}

}  // namespace twbmr
