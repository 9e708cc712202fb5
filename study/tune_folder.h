// A tuning into a folder (twbmr tune): the job's stages run with a
// checkpoint appended as they go, then DIR/gains.yaml, DIR/history.csv, the
// tuned set's metrics and report, and a warning for a set that never
// settles where its cost runs. A resumed run continues in its own folder.
#pragma once

#include <string>
#include <vector>

#include "core/run_metrics.h"
#include "job/job.h"
#include "tuner/tuner.h"

namespace twbmr {

struct TuneFolderSpec {
  std::string job;
  std::string plant;
  std::string identified;  // an identification result: nominal plant and uncertainty.identified
  std::string out;  // empty: tune_out
  int threads = 0;
  std::string seed;  // empty: the job's
  bool quiet = false;
  bool no_report = false;
  std::string resume;   // DIR of an interrupted run
  long stop_after = 0;  // evaluations, then stop as if interrupted
  int seeds = 1;        // independent tunings from seeds S, S+1, ...: the best is kept (study/tune_seeds.h)
  double budget = 1;    // every stage's screen and evaluations scaled by this fraction (quick checks)
};

// The tuned set's report draws its figures with as many gnuplot processes
// as the tuning had threads.
int ReportProcesses(const TuneFolderSpec& o);

// What one tuning into a folder found, for a study over seeds.
struct TuneOutcome {
  int status = 0;
  TuneResult result;
  std::vector<std::string> names;    // the job's scenarios
  std::vector<RunMetrics> metrics;   // the tuned set's, one per scenario (none when interrupted)
  Job tuned;                         // the job with the set's tuned options applied
};

// Runs the tuning, prints its summary and returns the exit status
// (InterruptExitStatus() when interrupted, with the best set written).
int TuneIntoFolder(const TuneFolderSpec& spec);

// The same for a job already read (job_hash: what its checkpoint is tied
// to); fills *outcome where given.
int TuneJobIntoFolder(const Job& job, const std::string& job_hash, const TuneFolderSpec& spec, TuneOutcome* outcome);

}  // namespace twbmr
