// twbmr check FILE [--update]: recompute recorded cost values, exit 1 on drift.
// twbmr check FILE --init JOB [--gains G] [--name N]: add a record of the job
// (and gain set) to FILE, created if need be, with its values now.
#include <memory>

#include "apps/command.h"
#include "study/check_run.h"

namespace twbmr {

std::function<int()> AddCheckCommand(CLI::App& app) {
  auto o = std::make_shared<RegressionCheckSpec>();
  CLI::App* sub = app.add_subcommand("check", "Recompute the cost values a regression file records; exit 1 on drift");
  sub->add_option("FILE", o->file, "Regression file (YAML), e.g. configs/regression.yaml")->required();
  sub->add_flag("--update", o->update, "Rewrite the records with the values now, on purpose");
  sub->add_option("--init", o->init, "Add a record of this job to FILE (created if need be), recorded now");
  sub->add_option("--gains", o->gains, "With --init: the gain file of the record; default: the job's gains");
  sub->add_option("--name", o->name, "With --init: the record's name; default: the job file's name");
  return [o] { return CheckRegressionFile(*o); };
}

}  // namespace twbmr
