// twbmr tune JOB [--out DIR] [--threads N] [--seed S] [--resume DIR] [--stop-after N]
#include <memory>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "study/tune_folder.h"

namespace twbmr {

std::function<int()> AddTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneFolderSpec>();
  CLI::App* sub = app.add_subcommand("tune", "Tune the gains as the job's tuning: stages describe");
  sub->add_option("JOB", o->job, "Job file (YAML) with a tuning: section")->required();
  sub->add_option("--plant", o->plant, "Nominal plant from this file's plant: mapping (e.g. twbmr identify's result)");
  AddIdentifiedOption(sub, &o->identified);
  sub->add_option("--out", o->out, "Output directory (default: tune_out)");
  AddThreadsOption(sub, &o->threads, "Threads (0: all cores)")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed, 0 to 2^64-1 (default: the job's tuning.seed)");
  sub->add_flag("--quiet", o->quiet, "No progress and no metrics table");
  sub->add_flag("--no-report", o->no_report, "Skip report.md and its figures");
  sub->add_option("--resume", o->resume, "Continue the interrupted run in DIR from DIR/checkpoint.csv (writes into DIR)");
  sub->add_option("--seeds", o->seeds, "Independent tunings from seeds S, S+1, ...: keeps the best, tabulates all in DIR/seeds.csv")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--budget", o->budget, "Scale every stage's screen and evaluations by this fraction (a quick check)")
      ->check(CLI::Range(1e-3, 1.0));
  sub->add_option("--stop-after", o->stop_after, "Stop as if interrupted after N evaluations (exit 130)")
      ->check(CLI::PositiveNumber);
  auto lanes = std::make_shared<int>(0);
  AddLanesOption(sub, lanes.get());
  return [o, lanes] {
    SetLanes(*lanes);
    return TuneIntoFolder(*o);
  };
}

}  // namespace twbmr
