// twbmr export GAINS --format ros2|json|cpp|c [--job JOB] [--plant FILE] [--node NAME] [--out FILE|DIR]
//   [--precision double|float] [--check [--cc CC]]
#include <memory>

#include "apps/command.h"
#include "study/export_run.h"

namespace twbmr {

std::function<int()> AddExportCommand(CLI::App& app) {
  auto o = std::make_shared<ExportSpec>();
  CLI::App* sub =
      app.add_subcommand("export", "Write a gain set as ROS 2 parameters, JSON, a C++ header or the whole controller in C");
  sub->add_option("GAINS", o->gains, "Gain set file (YAML), e.g. reports/robot/gains.yaml")->required();
  sub->add_option("--format", o->format, "ros2 | json | cpp | c (NAME.h and NAME.c in the folder --out)")->required();
  sub->add_option("--job", o->job, "Job whose controller options to export; default: the one the gain file names");
  sub->add_option("--plant", o->plant,
                  "Nominal plant from this file's plant: mapping; default: the plant the set was tuned on");
  sub->add_option("--identified", o->identified,
                  "The identification to export against (NAME_TUNED_*, --check's runs); default: the one the set was tuned "
                  "against (the gain file's tuned_for:)");
  sub->add_option("--node", o->node, "ROS 2 node name, also the header's namespace (default twbmr_controller)");
  sub->add_option("--out", o->out, "Write here (default, and -: standard output); for --format c, the folder");
  sub->add_option("--precision", o->precision, "--format c: double (default) or float");
  sub->add_flag("--check", o->check,
                "--format c: compile the code and compare its torques with the simulator's on every scenario of the job");
  sub->add_option("--cc", o->cc, "--check's C compiler (default: $CC, else cc)");
  return [o] { return ExportGainSet(*o); };
}

}  // namespace twbmr
