// twbmr identify JOB [--log FILE.csv] [--out FILE.yaml] [--report DIR]
#include <memory>

#include "apps/command.h"
#include "study/identify_run.h"

namespace twbmr {

std::function<int()> AddIdentifyCommand(CLI::App& app) {
  auto o = std::make_shared<IdentifyRunSpec>();
  CLI::App* sub = app.add_subcommand("identify", "Estimate the job's free plant parameters from a log (ceres)");
  sub->add_option("JOB", o->job, "Job file (YAML) with an identify: section")->required();
  sub->add_option("--log", o->log, "Log to identify from (CSV); default: identify.log");
  sub->add_option("--out", o->out, "Write the identification result here (YAML)");
  sub->add_option("--report", o->report, "Also write a report with the fit figure into this directory");
  sub->add_flag("--quiet", o->quiet, "No progress line on stderr");
  return [o] { return IdentifyFromLog(*o); };
}

}  // namespace twbmr
