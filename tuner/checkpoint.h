// DIR/checkpoint.csv: every evaluation of a tuning run with its exact point and
// result, so that `twbmr tune --resume DIR` can replay an interrupted run
// instead of simulating it again. Numbers are hexadecimal floating point:
// replay needs the exact bits.
#pragma once

#include <string>
#include <vector>

#include "tuner/tuner.h"

namespace twbmr {

std::string FormatCheckpointCsv(const TuneResult& r, const std::string& job_hash, unsigned long seed);

// The rows of a checkpoint written for this job and seed; an InputError
// (file:line) when it is missing, malformed or from another job or seed.
std::vector<HistoryRow> ReadCheckpoint(const std::string& path, const std::string& job_hash, unsigned long seed);

}  // namespace twbmr
