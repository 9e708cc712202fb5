#include "study/robustness_run.h"

#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/interrupt.h"
#include "batch/processes.h"
#include "io/job_reader.h"
#include "io/job_selection.h"
#include "io/uncertainty_reader.h"
#include "io/yaml_reader.h"
#include "report/robustness_report.h"
#include "verify/nominal_runs.h"
#include "verify/verdicts.h"

namespace twbmr {

int VerifyRobustness(const RobustnessSpec& o) {
  Job job = LoadJob(o.job, "", o.identified);
  for (const std::string& w : job.warnings) std::cerr << "twbmr: warning: " << w << "\n";
  RequireScenarios(job);
  if (!job.uncertainty) throw InputError(o.job + ": uncertainty: missing; robustness draws the plants it describes");
  const Gains gains = ResolveGains(&job, o.gains);
  RobustnessOptions options;
  options.samples = o.samples > 0 ? o.samples : job.uncertainty->samples;
  const CostSpec criteria = RobustnessCriteria(job);
  const double per_sample = KeptBytesPerSample(job, criteria);
  if (per_sample * options.samples > kMaxRobustnessBytes) {
    throw InputError(fmt::format("{}: {} samples keep about {:.3g} GB of runs ({:.3g} kB a sample over {} scenarios); "
                                 "the bound is {:.3g} GB, {} samples for this job",
                                 o.samples > 0 ? "--samples" : o.job + ": uncertainty.samples", options.samples,
                                 per_sample * options.samples / 1e9, per_sample / 1e3, criteria.scenarios.size(),
                                 kMaxRobustnessBytes / 1e9, static_cast<long>(kMaxRobustnessBytes / per_sample)));
  }
  options.seed = o.seed.empty() ? job.uncertainty->seed : ParseSeedOption(o.seed);
  options.threads = o.threads;
  options.out_dir = o.out;
  options.gains_file = o.gains.empty() ? "(the job's)" : o.gains;
  options.progress = !o.quiet;
  Uncertainty u = *job.uncertainty;
  u.seed = options.seed;
  InstallInterruptHandlers();
  CheckDraws(u, job.plant, options.samples, Stream::kVerification, o.job + ": uncertainty");
  const auto results = RunRobustness(job, gains, criteria, options);
  const bool stopped = AgreeStop();
  if (!IsRootProcess()) return stopped ? InterruptExitStatus() : 0;  // rank 0 alone writes
  if (stopped) {
    std::cerr << "twbmr: robustness interrupted; nothing written\n";
    return InterruptExitStatus();
  }
  std::vector<RecordedRun> nominal;  // the steady torques the written report draws
  if (!o.out.empty()) {
    std::vector<std::string> names;
    for (const ScenarioRobustness& r : results) names.push_back(r.scenario);
    nominal = RecordNominalRuns(job, gains, names);
  }
  std::cout << fmt::format("{} samples per scenario, plant seed {}\n", options.samples, options.seed)
            << SummariseRobustness(job, u, criteria, results, nominal, options);
  if (!o.out.empty()) std::cout << "\nwrote " << o.out << "/samples.csv and " << o.out << "/report.md\n";
  if (!o.quiet && ProcessCount() > 1) std::cerr << FormatTraffic(CollectiveTrafficSoFar()) << "\n";
  // The verdict is the exit status: 1 when a requirement is not met, 3 when
  // none is unmet but some need more samples to tell.
  const std::vector<RequirementVerdict> verdicts = JudgeRequirements(criteria, results);
  for (const RequirementVerdict& v : verdicts) {
    if (v.verdict == Verdict::kMet) continue;
    std::cerr << fmt::format("twbmr: {}: {} <= {} with probability {}: {} ({} of {} samples, 95 % interval {:.4g} to {:.4g})\n",
                             v.scenario, v.requirement.metric, v.requirement.max, v.requirement.probability,
                             VerdictText(v.verdict), v.met, v.samples, v.low, v.high);
  }
  return VerdictStatus(verdicts);
}

}  // namespace twbmr
