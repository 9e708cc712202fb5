// The processes a run is spread over: one, or the ranks of an MPI job
// (`mpirun -np N twbmr ...`, `srun twbmr ...`). Every rank runs the same
// command on the same job: it parses the job, runs the search and takes the
// same decisions, because every batch's results and every stop decision are
// shared by all ranks. Only the evaluation of a batch is split (MpiEvaluator),
// and only rank 0 writes files and prints.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

// MPI for the life of main, when the process was started by an MPI launcher
// (Open MPI, MPICH/Hydra, Slurm's PMI); one process otherwise. Builds without
// MPI are always one process.
class ProcessSession {
 public:
  ProcessSession(int* argc, char*** argv);
  ~ProcessSession();
  ProcessSession(const ProcessSession&) = delete;
  ProcessSession& operator=(const ProcessSession&) = delete;
};

int ProcessRank();   // 0 .. ProcessCount()-1
int ProcessCount();  // 1 without MPI
inline bool IsRootProcess() { return ProcessRank() == 0; }

// Ends every rank of the job with this status (MPI_Abort); exits this process
// otherwise.
[[noreturn]] void AbortAllProcesses(int status);

// Every rank's doubles, rank 0's first: a collective (one process: its own).
std::vector<double> AllGatherDoubles(const std::vector<double>& mine);

// The shared task counter of a batch (an MPI window on rank 0). StartClaims,
// a collective, sets it to 0; ClaimTasks(k) then hands this rank the first of
// the next k task indices (claims past the batch's end return indices past
// it). One process: a plain counter.
void StartClaims();
int ClaimTasks(int k);

// What the batches' collectives have cost so far: the overhead of
// distributing a batch.
struct CollectiveTraffic {
  long batches = 0;
  double bytes = 0;    // gathered into each rank
  double seconds = 0;  // in MPI calls (claims and collectives) on this rank, waiting for the slowest rank included
};
CollectiveTraffic CollectiveTrafficSoFar();
void CountCollective(double bytes, double seconds);
// "mpi: N ranks, B batches, ... per batch".
std::string FormatTraffic(const CollectiveTraffic& t);

// True when SIGINT/SIGTERM (or RequestStop) reached any rank; then it is
// raised on every rank, so that all of them stop at the same batch. A
// collective: every rank calls it at the same point of the run.
bool AgreeStop();

}  // namespace twbmr
