// A tuning into a folder (twbmr tune): the job's stages run with a
// checkpoint appended as they go, then DIR/gains.yaml, DIR/history.csv, the
// tuned set's metrics and report, and a warning for a set that never
// settles where its cost runs. A resumed run continues in its own folder.
#pragma once

#include <string>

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
};

// Runs the tuning, prints its summary and returns the exit status
// (InterruptExitStatus() when interrupted, with the best set written).
int TuneIntoFolder(const TuneFolderSpec& spec);

}  // namespace twbmr
