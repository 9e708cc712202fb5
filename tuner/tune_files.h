// The files a tuning run leaves: DIR/gains.yaml (a gain set of docs/model.md §8 with
// its cost, metrics and provenance), DIR/history.csv and DIR/starts.csv.
#pragma once

#include <string>
#include <vector>

#include "job/job.h"
#include "objectives/metrics.h"
#include "tuner/tuner.h"

namespace twbmr {

struct Provenance {
  std::string job_file;
  std::string job_hash;  // FNV-1a 64 of the job file's bytes
  unsigned long seed = 1;
  int threads = 1;       // recorded, not part of the answer
};

std::string FormatGainsYaml(const TuneResult& r, const Provenance& p, const Job& job,
                            const std::vector<RunMetrics>& metrics);

std::string FormatHistoryCsv(const TuneResult& r);

// DIR/starts.csv: every start of every stage, its rounds of successive
// halving, evaluations and best cost; and the same as one line a stage with
// the best, median and worst of the starts.
std::string FormatStartsCsv(const TuneResult& r);
std::string FormatStartsSummary(const TuneResult& r);

}  // namespace twbmr
