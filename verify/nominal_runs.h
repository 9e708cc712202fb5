// A gain set's nominal runs, recorded row by row: what the reports draw and
// tabulate (report/ presents them and simulates nothing itself).
#pragma once

#include <string>
#include <vector>

#include "core/simulator.h"
#include "job/job.h"
#include "objectives/metrics.h"

namespace twbmr {

struct RecordedRun {
  std::string scenario;
  std::vector<Sample> rows;
  RunMetrics metrics;  // of the rows
};

// The runs of the named scenarios of the job, in that order; none named:
// every scenario of the job, in job order.
std::vector<RecordedRun> RecordNominalRuns(const Job& job, const Gains& gains,
                                           const std::vector<std::string>& scenarios = {});

}  // namespace twbmr
