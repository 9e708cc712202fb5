// twbmr template [--reference]: a commented job to start from, or the job
// reference (docs/jobs.md).
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "io/job_keys.h"
#include "io/job_template.h"

namespace twbmr {

std::function<int()> AddTemplateCommand(CLI::App& app) {
  auto reference = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("template", "Print a commented job to start from (or, with --reference, every key of a job)");
  sub->add_flag("--reference", *reference, "Print the job reference (docs/jobs.md) instead");
  return [reference] {
    std::cout << (*reference ? FormatJobReference() : FormatJobTemplate());
    return 0;
  };
}

}  // namespace twbmr
