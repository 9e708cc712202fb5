#include "study/identify_run.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/interrupt.h"
#include "identify/identifier.h"
#include "identify/identify_result.h"
#include "io/atomic_file.h"
#include "io/file_hash.h"
#include "io/job_reader.h"
#include "io/log_csv.h"
#include "io/log_units.h"
#include "report/identify_report.h"

namespace twbmr {
namespace {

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

}  // namespace

int IdentifyFromLog(const IdentifyRunSpec& o) {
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

}  // namespace twbmr
