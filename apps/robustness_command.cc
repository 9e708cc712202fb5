// twbmr robustness JOB --gains G [--samples N] [--seed S] [--threads T] [--out DIR]:
// Monte-Carlo verification of a gain set over the job's uncertain plants.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "verify/verdicts.h"
#include "apps/job_gains.h"
#include "base/input_error.h"
#include "base/interrupt.h"
#include "batch/processes.h"
#include "io/job_reader.h"
#include "io/yaml_reader.h"
#include "io/uncertainty_reader.h"
#include "report/robustness_report.h"

namespace twbmr {
namespace {

struct RobustnessCommandOptions {
  std::string job, gains, out, identified;
  int samples = 0;
  std::string seed;
  int threads = 0;
  bool quiet = false;
};

int RunRobustnessCommand(const RobustnessCommandOptions& o) {
  Job job = LoadJob(o.job, "", o.identified);
  PrintJobWarnings(job);
  RequireScenarios(job);
  if (!job.uncertainty) throw InputError(o.job + ": uncertainty: missing; robustness draws the plants it describes");
  const Gains gains = ResolveGains(&job, o.gains);
  RobustnessOptions options;
  options.samples = o.samples > 0 ? o.samples : job.uncertainty->samples;
  const CostSpec criteria = RobustnessCriteria(job);
  const double per_sample = KeptBytesPerSample(job, criteria);
  if (per_sample * options.samples > kMaxRobustnessBytes) {
    throw InputError(fmt::format("{}: {} samples keep about {:.3g} GB of runs ({:.3g} kB a sample over {} scenarios); "
                                 "the bound is {:.3g} GB, {} samples for this job",
                                 o.samples > 0 ? "--samples" : o.job + ": uncertainty.samples", options.samples,
                                 per_sample * options.samples / 1e9, per_sample / 1e3, criteria.scenarios.size(),
                                 kMaxRobustnessBytes / 1e9, static_cast<long>(kMaxRobustnessBytes / per_sample)));
  }
  options.seed = o.seed.empty() ? job.uncertainty->seed : ParseSeedOption(o.seed);
  options.threads = o.threads;
  options.out_dir = o.out;
  options.gains_file = o.gains.empty() ? "(the job's)" : o.gains;
  options.progress = !o.quiet;
  Uncertainty u = *job.uncertainty;
  u.seed = options.seed;
  InstallInterruptHandlers();
  CheckDraws(u, job.plant, options.samples, Stream::kVerification, o.job + ": uncertainty");
  const auto results = RunRobustness(job, gains, criteria, options);
  const bool stopped = AgreeStop();
  if (!IsRootProcess()) return stopped ? InterruptExitStatus() : 0;  // rank 0 alone writes
  if (stopped) {
    std::cerr << "twbmr: robustness interrupted; nothing written\n";
    return InterruptExitStatus();
  }
  std::cout << fmt::format("{} samples per scenario, plant seed {}\n", options.samples, options.seed)
            << SummariseRobustness(job, gains, u, criteria, results, options);
  if (!o.out.empty()) std::cout << "\nwrote " << o.out << "/samples.csv and " << o.out << "/report.md\n";
  if (!o.quiet && ProcessCount() > 1) std::cerr << FormatTraffic(CollectiveTrafficSoFar()) << "\n";
  // The verdict is the exit status: 1 when a requirement is not met, 3 when
  // none is unmet but some need more samples to tell.
  const std::vector<RequirementVerdict> verdicts = JudgeRequirements(criteria, results);
  for (const RequirementVerdict& v : verdicts) {
    if (v.verdict == Verdict::kMet) continue;
    std::cerr << fmt::format("twbmr: {}: {} <= {} with probability {}: {} ({} of {} samples, 95 % interval {:.4g} to {:.4g})\n",
                             v.scenario, v.requirement.metric, v.requirement.max, v.requirement.probability,
                             VerdictText(v.verdict), v.met, v.samples, v.low, v.high);
  }
  return VerdictStatus(verdicts);
}

}  // namespace

std::function<int()> AddRobustnessCommand(CLI::App& app) {
  auto o = std::make_shared<RobustnessCommandOptions>();
  CLI::App* sub = app.add_subcommand("robustness", "Monte-Carlo verification of a gain set over the job's uncertain plants");
  sub->add_option("JOB", o->job, "Job file (YAML) with an uncertainty: section")->required();
  sub->add_option("--gains", o->gains, "Gain set file; default: the job's gains");
  AddIdentifiedOption(sub, &o->identified);
  sub->add_option("--samples", o->samples, "Plant samples per scenario; default: uncertainty.samples")
      ->check(CLI::Range(1, kMaxPlantSamples));
  sub->add_option("--seed", o->seed,
                  "Plant seed (0 to 2^64-1); default: uncertainty.seed. Verification draws plants and noise from "
                  "its own stream of it, never the tuning's");
  AddThreadsOption(sub, &o->threads, "Threads; default: OpenMP's (the result does not depend on it)");
  sub->add_option("--out", o->out, "Write samples.csv, report.md and its figures here");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  auto lanes = std::make_shared<int>(0);
  AddLanesOption(sub, lanes.get());
  return [o, lanes] {
    SetLanes(*lanes);
    return RunRobustnessCommand(*o);
  };
}

}  // namespace twbmr
