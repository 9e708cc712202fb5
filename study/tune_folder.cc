#include "study/tune_folder.h"

#include <algorithm>
#include <functional>
#include <future>
#include <iostream>
#include <memory>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "io/gain_file.h"
#include "io/job_selection.h"
#include "objectives/metrics.h"
#include "batch/processes.h"
#include "report/metrics_table.h"
#include "io/atomic_file.h"
#include "io/folder_lock.h"
#include "tuner/checkpoint.h"
#include "base/interrupt.h"
#include "io/job_reader.h"
#include "report/report.h"
#include "io/file_hash.h"
#include "tuner/tune_files.h"
#include "verify/tune_checks.h"
#include "study/tune_seeds.h"
#include "tuner/stage_variants.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

// A set that stays up but never settles in a scenario its last stage's cost
// runs is a result a user should not miss in a table.
// The advice fits the job: a cost that does not require settling is told to,
// one that does was not met by any set the search found.
void WarnNeverSettled(const CostSpec& cost, const std::vector<std::string>& names, const std::vector<RunMetrics>& metrics) {
  const bool required = std::any_of(cost.requirements.begin(), cost.requirements.end(),
                                    [](const Requirement& q) { return q.metric == "settle_all"; });
  const std::string advice =
      required ? "its stage requires settle_all, and the search found no set that meets it: raise the stage's budget or "
                 "screen, widen the bounds that the set ends at, or check that the robot is within the job's envelope "
                 "(docs/robot.md)"
               : "require settle_all in the last stage's cost";
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const bool costed = std::find(cost.scenarios.begin(), cost.scenarios.end(), names[i]) != cost.scenarios.end();
    if (costed && !Failed(metrics[i].outcome) && NeverSettled(metrics[i], metrics[i].settle_all)) {
      std::cerr << fmt::format("twbmr: warning: the tuned set never settles in scenario '{}' (a signal is still outside "
                               "its band at {} s): {}\n",
                               names[i], metrics[i].t_end, advice);
    }
  }
}

// `work` on a thread of its own where the tuning has more than one thread
// and one can be had, else at once. An exception comes out of Await; a
// future left unawaited still waits for the work to end.
std::future<void> Beside(int threads, const std::function<void()>& work) {
  if (threads != 1) {
    try {
      return std::async(std::launch::async, work);
    } catch (const std::system_error&) {
      // No thread to be had: the work is done here.
    }
  }
  work();
  return {};
}

void Await(std::future<void>& work) {
  if (work.valid()) work.get();
}

}  // namespace

int ReportProcesses(const TuneFolderSpec& o) {
  return o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
}

int TuneIntoFolder(const TuneFolderSpec& o) {
  Job job = LoadJob(o.job, o.plant, o.identified);
  if (job.tuning && o.budget != 1) {
    for (StageSpec& stage : job.tuning->stages) stage = WithBudgetScaled(stage, o.budget);
  }
  for (const std::string& w : job.warnings) std::cerr << "twbmr: warning: " << w << "\n";
  if (o.seeds > 1) return TuneSeeds(job, HashFile(o.job), o);
  return TuneJobIntoFolder(job, HashFile(o.job), o, nullptr);
}

int TuneJobIntoFolder(const Job& job, const std::string& job_hash, const TuneFolderSpec& o, TuneOutcome* outcome) {
  if (!job.tuning) throw InputError(o.job + ": tuning: missing; the job has nothing to tune");
  if (!job.gains) throw InputError(o.job + ": gains: missing; tuning starts from the job's gains");
  // A resumed run continues in its own folder: writing elsewhere would leave
  // two half-stories, and the finished files belong beside their checkpoint.
  if (!o.resume.empty() && !o.out.empty()) {
    throw InputError("--out: --resume DIR writes into DIR; give --resume alone");
  }
  const std::string out = !o.resume.empty() ? o.resume : o.out.empty() ? "tune_out" : o.out;
  TuneOptions options;
  options.threads = o.threads;
  options.seed = o.seed.empty() ? job.tuning->seed : ParseSeedOption(o.seed);
  options.progress = !o.quiet;
  options.stop_after = o.stop_after;
  const std::string checkpoint = out + "/checkpoint.csv";
  if (!o.resume.empty()) options.replay = ReadCheckpoint(checkpoint, job_hash, options.seed);
  CheckTuning(job, *job.tuning);  // before any file is created
  options.checked = true;
  // Every rank of an MPI job runs the search; rank 0 alone writes.
  const bool writes = IsRootProcess();
  std::unique_ptr<FolderLock> folder;
  std::unique_ptr<CheckpointLog> log;
  if (writes) {
    MakeDirectories(out, "output");
    folder = std::make_unique<FolderLock>(out);  // until the last file is written
    log = std::make_unique<CheckpointLog>(checkpoint, job_hash, options.seed, !o.resume.empty());
    options.on_record = [&log](const HistoryRow& row) { log->Append(row); };
  }
  InstallInterruptHandlers();
  const TuneResult r = Tune(job, *job.tuning, options);
  if (!writes) return r.interrupted ? InterruptExitStatus() : 0;
  log->Close();
  // Always: an interrupted run resumes from it, a finished one documents
  // itself. Its rows are formatted beside the tuned set's nominal runs
  // below, where the tuning has more than one thread: the two are the
  // serial end of a tuning.
  std::future<void> checkpoint_written =
      Beside(o.threads, [&] { WriteFileAtomically(checkpoint, FormatCheckpointCsv(r, job_hash, options.seed)); });

  if (!r.stabilising && !r.interrupted) {
    Await(checkpoint_written);
    std::cerr << "twbmr: no stabilising gain set was found within the bounds of stage '" << r.stages.back().name
              << "': every evaluated set failed (fell, non-finite or singular); widen the bounds or change the start\n";
    return 1;
  }
  // The metrics and the report of the set as it was tuned: with its options.
  Job tuned = job;
  if (r.options_tuned) ApplyControllerOptions(r.best_set, &tuned, out + "/gains.yaml");
  std::vector<RunMetrics> metrics;
  std::vector<std::string> names;
  // After a stop the best set is written at once. Its metrics and report
  // (more runs, as long as the job's scenarios) are left to `twbmr report`,
  // so that no stop waits for them.
  if (!r.interrupted) {
    for (const Scenario& sc : tuned.scenarios) {
      metrics.push_back(EvaluateScenario(tuned.plant, r.best, sc));
      names.push_back(sc.name);
    }
  }
  Await(checkpoint_written);
  const Provenance p{o.job, job_hash, options.seed, o.threads};
  WriteFileAtomically(out + "/gains.yaml", FormatGainsYaml(r, p, tuned, metrics));
  WriteFileAtomically(out + "/history.csv", FormatHistoryCsv(r));
  WriteFileAtomically(out + "/starts.csv", FormatStartsCsv(r));
  if (!o.quiet) std::cout << FormatStartsSummary(r);
  if (!o.no_report && !r.interrupted) {
    WriteReport(tuned, r.best, RecordNominalRuns(tuned, r.best),
                {out, out + "/gains.yaml", out + "/history.csv", std::nullopt, std::nullopt, ReportProcesses(o)});
  }
  std::cout << fmt::format("{} evaluations ({} replayed from the checkpoint), final cost {:.6g}{}; wrote {}/gains.yaml and {}/history.csv\n",
                           r.evaluations, r.replayed, r.final_cost, r.interrupted ? " (interrupted)" : "", out, out);
  if (!o.quiet && !metrics.empty()) std::cout << FormatMetricsTable(names, metrics);
  WarnNeverSettled(job.tuning->stages.back().cost, names, metrics);
  int status = r.interrupted ? InterruptExitStatus() : 0;
  if (!r.interrupted) {
    const std::vector<RequirementCheck> requirements = CheckRequirements(job.tuning->stages.back().cost, names, metrics);
    const std::vector<BoundCheck> bounds = ParametersAtBounds(*job.tuning, r.best_set);
    if (!o.quiet) std::cout << FormatTuneChecks(requirements, bounds);
    for (const std::string& w : TuneCheckWarnings(requirements, bounds)) std::cerr << "twbmr: warning: " << w << "\n";
    if (MissesARequirement(requirements)) {
      std::cerr << fmt::format("twbmr: the tuned set misses a requirement of stage '{}' on the nominal plant "
                               "(exit {}): tuned, but not good enough\n",
                               job.tuning->stages.back().name, kExitRequirementMissed);
      status = kExitRequirementMissed;
    }
  }
  if (!o.quiet && ProcessCount() > 1) std::cerr << FormatTraffic(CollectiveTrafficSoFar()) << "\n";
  if (outcome) *outcome = {status, r, names, metrics, tuned};
  if (r.interrupted) {
    std::cout << fmt::format("no metrics or report for an interrupted run: `twbmr tune {} --resume {}` finishes it, "
                             "`twbmr report {} --gains {}/gains.yaml` reports this set\n", o.job, out, o.job, out);
  }
  return status;
}

}  // namespace twbmr
