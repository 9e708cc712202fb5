// twbmr report JOB [--gains FILE] --out DIR [--history FILE] [--claims FILE] [--figures FILE]
#include <iostream>
#include <memory>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "io/deployed_controller.h"
#include "io/claims_file.h"
#include "io/figures_file.h"
#include "io/job_reader.h"
#include "report/report.h"

namespace twbmr {
namespace {

struct ReportCommandOptions {
  std::string job, gains, out, history, claims, figures, identified;
};

int RunReport(const ReportCommandOptions& o) {
  Job job = LoadJobForGainFile(o.job, "", o.identified, o.gains);
  PrintJobWarnings(job);
  RequireScenarios(job);
  const Gains gains = ResolveGains(&job, o.gains);
  ReportOptions options{o.out, o.gains, o.history, std::nullopt, std::nullopt};
  if (!o.claims.empty()) options.claims = ReadClaimsFile(o.claims);
  if (!o.figures.empty()) options.figures = ReadFiguresFile(o.figures);
  const std::string failed = WriteReport(job, gains, RecordNominalRuns(job, gains), options);
  std::cout << "wrote " << o.out << "/report.md" << (failed.empty() ? "" : " (figures missing: " + failed + ")") << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportCommandOptions>();
  CLI::App* sub = app.add_subcommand("report", "Write report.md, its figures and a metrics table for a gain set");
  sub->add_option("JOB", o->job, "Job file (YAML)")->required();
  sub->add_option("--gains", o->gains, "Gain set file; default: the job's gains");
  AddIdentifiedOption(sub, &o->identified);
  sub->add_option("--out", o->out, "Report directory")->required();
  sub->add_option("--history", o->history, "Tuning history.csv, for the convergence figure");
  sub->add_option("--claims", o->claims, "Claims file (configs/paper_claims.yaml: the paper's) to hold the runs against");
  sub->add_option("--figures", o->figures, "Figures file (configs/paper_figures.yaml: the paper's) to draw");
  return [o] { return RunReport(*o); };
}

}  // namespace twbmr
