// twbmr poles JOB [--scenario NAME] [--max-overshoot RAD] [--step S] [--max-rate R] [--k1 K] [--k2 K]
//                  [--tilts a,b,... [--out DIR]]
#include <memory>

#include "apps/command.h"
#include "study/poles.h"

namespace twbmr {

std::function<int()> AddPolesCommand(CLI::App& app) {
  auto o = std::make_shared<PolesSpec>();
  CLI::App* sub = app.add_subcommand("poles", "Best linear pole placement of the balancing loop under an overshoot bound");
  sub->add_option("JOB", o->job, "Job file (YAML)")->required();
  sub->add_option("--gains", o->gains, "Gain set for the gains the design leaves alone; default: the job's");
  sub->add_option("--scenario", o->scenario, "Scenario to simulate")->capture_default_str();
  sub->add_option("--max-overshoot", o->max_overshoot, "Overshoot bound (rad)")->capture_default_str();
  sub->add_option("--step", o->step, "Grid step of the pole rates (1/s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--k1", o->k1, "Switching gain of the designs")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--k2", o->k2, "Reaching gain of the designs (1/s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--max-rate", o->max_rate, "Fastest pole rate tried (1/s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--tilts", o->tilts, "Initial tilts (rad) to rerun the grid from, comma separated; bands and bound scale with them")
      ->delimiter(',')->check(CLI::PositiveNumber);
  sub->add_option("--out", o->out, "With --tilts: write DIR/tilt.csv and DIR/tilt.png");
  sub->add_flag("--quiet", o->quiet, "No progress line on stderr");
  auto lanes = std::make_shared<int>(0);
  AddLanesOption(sub, lanes.get());
  return [o, lanes] {
    SetLanes(*lanes);
    return RunPoles(*o);
  };
}

}  // namespace twbmr
