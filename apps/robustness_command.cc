// twbmr robustness JOB --gains G [--samples N] [--seed S] [--threads T] [--out DIR]:
// Monte-Carlo verification of a gain set over the job's uncertain plants.
#include <memory>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "core/lanes.h"
#include "core/uncertainty.h"
#include "study/robustness_run.h"

namespace twbmr {

std::function<int()> AddRobustnessCommand(CLI::App& app) {
  auto o = std::make_shared<RobustnessSpec>();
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
    return VerifyRobustness(*o);
  };
}

}  // namespace twbmr
