// twbmr identify JOB [--log FILE.csv] [--out FILE.yaml] [--report DIR]
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "io/atomic_file.h"
#include "identify/identifier.h"
#include "report/identify_report.h"
#include "identify/identify_result.h"
#include "base/input_error.h"
#include "base/interrupt.h"
#include "io/job_reader.h"
#include "io/log_csv.h"
#include "io/log_units.h"
#include "io/file_hash.h"

namespace twbmr {
namespace {

struct IdentifyOptions {
  std::string job;
  std::string log;
  std::string out = "identified.yaml";
  std::string report;
  bool quiet = false;
};

void Print(const IdentifyResult& r, const std::string& out) {
  for (const ParameterEstimate& e : r.estimates) {
    if (std::isfinite(e.limit_95)) {
      std::cout << fmt::format("{:>4} = {:<12.6g} at its {} bound, {} {:.3g} at 95 %\n", EstimateName(e.param), e.value,
                               e.at_lower ? "lower" : "upper", e.at_lower ? "<" : ">", e.limit_95);
      continue;
    }
    std::cout << fmt::format("{:>4} = {:<12.6g} +- {:.3g} ({})\n", EstimateName(e.param), e.value, e.std_dev, e.RelativeStd());
  }
  std::cout << fmt::format("{} iterations ({}), {:.2f} s; condition {:.3g}; written to {}\n", r.iterations, r.termination,
                           r.seconds, r.condition, out);
  for (const std::string& w : r.warnings) std::cerr << "twbmr: warning: " << w << "\n";
}

int RunIdentify(const IdentifyOptions& o) {
  const Job job = LoadJob(o.job);
  if (!job.identify) throw InputError(o.job + ": identify: missing; the job names nothing to identify");
  IdentifySpec spec = *job.identify;
  if (!o.log.empty()) spec.log = o.log;
  if (spec.log.empty()) throw InputError(o.job + ": identify.log: missing; give it in the job or with --log FILE");
  const LogData log = ReadLog(spec.log, spec.layout);
  CheckLogUnits(log, spec.layout);
  if (!o.quiet) std::cout << LogSummary(log) << "\n";
  InstallInterruptHandlers();
  IdentifyResult result;
  try {
    result = Identify(job.plant, spec, log, !o.quiet);
  } catch (const NotIdentifiable& e) {
    std::cerr << "twbmr: cannot identify: " << e.what() << "\n";
    return 1;
  }
  const std::string parent = std::filesystem::path(o.out).parent_path().string();
  if (!parent.empty()) MakeDirectories(parent, "output");
  WriteFileAtomically(o.out, FormatIdentifyYaml(result, {o.job, HashFile(o.job), spec.log, HashFile(spec.log)}));
  Print(result, o.out);
  if (!o.report.empty()) WriteIdentifyReport(o.report, o.job, job.plant, spec, log, result);
  if (result.interrupted) return InterruptExitStatus();
  return 0;
}

}  // namespace

std::function<int()> AddIdentifyCommand(CLI::App& app) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* sub = app.add_subcommand("identify", "Estimate the job's free plant parameters from a log (ceres)");
  sub->add_option("JOB", o->job, "Job file (YAML) with an identify: section")->required();
  sub->add_option("--log", o->log, "Log to identify from (CSV); default: identify.log");
  sub->add_option("--out", o->out, "Write the identification result here (YAML)");
  sub->add_option("--report", o->report, "Also write a report with the fit figure into this directory");
  sub->add_flag("--quiet", o->quiet, "No progress line on stderr");
  return [o] { return RunIdentify(*o); };
}

}  // namespace twbmr
