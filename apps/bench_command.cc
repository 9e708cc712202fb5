// twbmr bench [JOB] [--scenario NAME] [--repeat N]: controller samples per
// second of the simulation core, one thread, no I/O.
#include <chrono>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "objectives/metrics.h"
#include "tuner/job_reader.h"

namespace twbmr {
namespace {

struct BenchOptions {
  std::string job = "configs/paper.yaml";
  std::string gains;
  std::string scenario = "balance";
  int repeat = 200;
};

int RunBench(const BenchOptions& o) {
  const Job job = LoadJob(o.job);
  const Gains gains = ResolveGains(job, o.gains);
  const Scenario& sc = SelectScenario(job, o.scenario);
  long long samples = 0;
  double checksum = 0;  // keeps the work observable to the optimiser
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < o.repeat; ++i) {
    const RunSummary s = Simulate(job.plant, gains, sc, [&](const Sample& row) {
      checksum += row.control.u1;
      return true;
    });
    samples += s.rows;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("scenario: {}\nruns: {}\nsamples: {}\nseconds: {:.4f}\n", sc.name, o.repeat, samples, seconds);
  std::cout << fmt::format("ms_per_run: {:.4f}\n", 1e3 * seconds / o.repeat);
  std::cout << fmt::format("steps_per_second: {:.0f}\n", samples / seconds);
  std::cerr << fmt::format("(checksum {:.6g})\n", checksum);
  return 0;
}

}  // namespace

std::function<int()> AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Measure the simulation core: controller samples per second");
  sub->add_option("JOB", o->job, "Job file (YAML)")->capture_default_str();
  sub->add_option("--gains", o->gains, "Gain set file; default: the job's gains");
  sub->add_option("--scenario", o->scenario, "Scenario to run")->capture_default_str();
  sub->add_option("--repeat", o->repeat, "Number of runs")->capture_default_str()->check(CLI::PositiveNumber);
  return [o] { return RunBench(*o); };
}

}  // namespace twbmr
