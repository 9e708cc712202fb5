// The hierarchical tuner: the job's stages in order (inner balancing loop
// first, paper §3.3). A stage may screen a quasi-random design first; its
// starts (the best screened points, else the current gains and random
// points) are searched each in a thread of its own, their costs served by a
// broker (tuner/cost_broker.h) as ready in one process, in lockstep batches
// of the batch evaluator otherwise; results are reduced by start index, so
// the gains do not depend on the thread count. In an MPI job every rank runs the same search and
// the batches are split over the ranks (batch/processes.h): searchers are
// then always served in lockstep, and stop decisions are agreed by all ranks.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "objectives/objective.h"
#include "job/job.h"
#include "tuner/searcher.h"

namespace twbmr {

struct TuneOptions {
  int threads = 0;            // 0: OpenMP's default
  unsigned long seed = 1;     // the job's unless overridden
  bool progress = true;       // progress lines on stderr
  // History of an interrupted run (twbmr tune --resume): its evaluations are
  // replayed, not simulated again. Rows in any order; empty: a fresh run.
  std::vector<HistoryRow> replay;
  // Stop as if interrupted after this many evaluations (0: never).
  long stop_after = 0;
  // Called with each evaluated batch, in the order the search made them
  // (convergence curves of the search benchmark).
  std::function<void(const std::vector<Evaluation>&)> on_batch;
  // Called with each new evaluation (not the replayed ones) as soon as it is
  // recorded, from any searcher's thread: the checkpoint appended as the run
  // goes (tuner/checkpoint.h), so that a killed run loses nothing gathered.
  std::function<void(const HistoryRow&)> on_record;
  // In an MPI job, tune with this rank's threads alone (a sweep hands whole
  // tunings to ranks); otherwise every rank takes part in every batch.
  bool in_this_process = false;
  // Serve the searchers in lockstep batches even in this process (the
  // result is the same either way; tests compare the two).
  bool lockstep = false;
  // The caller has run CheckTuning on this job (before creating its files).
  bool checked = false;
};

// Where one start of a stage ended: how a user sees whether the starts
// agree (the spread) or one of them found what the others missed.
struct StartSummary {
  int start = 0;
  int evaluations = 0;
  double best_cost = 0;
  int rounds = 1;  // rounds of successive halving it took part in
};

struct StageResult {
  std::string name;
  double cost = 0;            // the stage cost of its best gains
  int evaluations = 0;
  int best_start = 0;
  std::vector<std::string> terminations;  // of the best start
  std::vector<StartSummary> starts;       // every start, in start order
  // The starts' best costs: best, median and worst.
  double SpreadBest() const;
  double SpreadMedian() const;
  double SpreadWorst() const;
};

struct TuneResult {
  Gains start;                // the job's gains
  Gains best;                 // after the last stage run
  GainSet best_set;           // best with the controller options it goes with
  bool options_tuned = false; // a stage freed boundary_layer or eps
  double final_cost = 0;      // the last stage's cost of best
  bool interrupted = false;
  bool stabilising = true;    // false when no evaluation of the last stage kept the robot up
  int evaluations = 0;
  int replayed = 0;           // of the evaluations, those taken from the checkpoint
  std::vector<StageResult> stages;
  std::vector<HistoryRow> history;  // in (stage, start, evaluation) order
};

// A stage's evaluation budget: screen + starts x its optimizers' evaluations.
long StageBudget(const StageSpec& stage);

// The set with a stage's held gains set to their values.
GainSet WithHolds(GainSet set, const std::vector<GainHold>& hold);

// The job's gains with its controller options: where tuning starts.
GainSet JobGainSet(const Job& job);

// Every optimizer of every stage as NLopt or pagmo would take it; an
// InputError naming the job's key otherwise. Tune calls it before any run.
void CheckTuning(const Job& job, const TuningSpec& spec);

TuneResult Tune(const Job& job, const TuningSpec& spec, const TuneOptions& options);

}  // namespace twbmr
