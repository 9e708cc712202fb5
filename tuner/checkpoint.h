// DIR/checkpoint.csv: every evaluation of a tuning run with its exact point and
// result, so that `twbmr tune --resume DIR` can replay an interrupted run
// instead of simulating it again. Numbers are hexadecimal floating point:
// replay needs the exact bits.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "tuner/tuner.h"

namespace twbmr {

std::string FormatCheckpointCsv(const TuneResult& r, const std::string& job_hash, unsigned long seed);

// The rows of a checkpoint written for this job and seed; an InputError
// (file:line) when it is missing, malformed or from another job or seed. A
// last line without its newline (the run was killed while writing it) is
// not a row.
std::vector<HistoryRow> ReadCheckpoint(const std::string& path, const std::string& job_hash, unsigned long seed);

// The checkpoint as the run goes: each new evaluation is appended to the file
// as soon as it is recorded, one write per row, so that a run killed by
// SIGKILL or the out-of-memory killer, or a dead MPI rank, loses nothing it
// had gathered. At the end the run replaces it with FormatCheckpointCsv's.
class CheckpointLog {
 public:
  // Fresh: the signature and header, replacing any file at path. Resumed: the
  // checkpoint just read, its rows kept and a cut last line dropped. An
  // InputError (before any work) when the file cannot be written.
  CheckpointLog(const std::string& path, const std::string& job_hash, unsigned long seed, bool resume);
  ~CheckpointLog();
  CheckpointLog(const CheckpointLog&) = delete;
  CheckpointLog& operator=(const CheckpointLog&) = delete;

  // From any thread. A failed write does not stop the search (the final
  // checkpoint is still written); it is said once on stderr.
  void Append(const HistoryRow& row);
  // Before the final checkpoint replaces the file.
  void Close();

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mu_;
  bool warned_ = false;
};

}  // namespace twbmr
