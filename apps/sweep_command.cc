// twbmr sweep JOB --stage NAME (--requirement METRIC --values a,b,... | --torque-limits a,b,...)
//   [--settle S] [--budget F] [--strategy NAME] [--out DIR] [--threads N]
#include <memory>
#include <string>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "study/sweep.h"

namespace twbmr {

std::function<int()> AddSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepSpec>();
  CLI::App* sub = app.add_subcommand("sweep", "Re-tune one stage per value: a Pareto front or a torque-limit search");
  sub->add_option("JOB", o->job, "Job file (YAML) with a tuning: section")->required();
  AddIdentifiedOption(sub, &o->identified);
  sub->add_option("--stage", o->stage, "Tuning stage to re-run")->required();
  sub->add_option("--requirement", o->requirement, "Metric whose requirement bound is swept (e.g. overshoot_alpha)");
  sub->add_option("--values", o->values, "Bounds to sweep, comma separated")->delimiter(',');
  sub->add_option("--torque-limits", o->torque_limits, "Per-wheel torque limits to sweep (N m), comma separated")
      ->delimiter(',')->check(CLI::PositiveNumber);
  sub->add_option("--torque-limit", o->torque_limit,
                  "Per-wheel torque limit (N m) of every scenario in a requirement sweep: a front a motor can drive")
      ->check(CLI::PositiveNumber);
  sub->add_option("--strategy", o->strategy,
                  "Search each point with this strategy of --strategies, at the stage's budget; 'stage': the stage's "
                  "own search (default: the file's sweep_strategy where its bounded problems pose this stage)");
  sub->add_option("--strategies", o->strategies, "Strategies file (twbmr bench --search's)")->capture_default_str();
  sub->add_option("--settle", o->settle, "Settling bound of the torque-limit search (s)")->capture_default_str();
  sub->add_option("--budget", o->budget, "Fraction of the stage's evaluations per value")
      ->capture_default_str()->check(CLI::Range(0.01, 10.0));
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  AddThreadsOption(sub, &o->threads, "Threads (0: all cores)");
  sub->add_flag("--quiet", o->quiet, "No progress lines");
  auto lanes = std::make_shared<int>(0);
  AddLanesOption(sub, lanes.get());
  return [o, lanes] {
    SetLanes(*lanes);
    return RunSweep(*o);
  };
}

}  // namespace twbmr
