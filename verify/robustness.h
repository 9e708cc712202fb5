// Monte-Carlo verification of a gain set (`twbmr robustness`): every
// scenario run on plant samples 0 .. n-1 of the job's uncertainty
// (docs/model.md §11), each run's metrics and envelope trace kept.
// report/robustness_report.h summarises them.
#pragma once

#include <string>
#include <vector>

#include "core/uncertainty.h"
#include "job/job.h"
#include "objectives/cost.h"

namespace twbmr {

struct RobustnessOptions {
  int samples = 0;     // 0: the job's uncertainty.samples
  std::uint64_t seed;  // the plant stream
  int threads = 0;     // 0: OpenMP's default
  std::string out_dir;
  std::string gains_file;  // shown in the report
  bool progress = true;
};

// One sample's run of one scenario.
// Rows kept for the envelopes: one in kTraceStride.
inline constexpr int kTraceStride = 10;

// What a run keeps every kTraceStride-th row.
struct RunTrace {
  std::vector<float> alpha, e_x, t;
};

// The metrics of runs that share a lane batch (core/lanes.h), and their traces.
std::vector<RunMetrics> TraceRuns(const PlantParams& nominal, const Gains& gains, const std::vector<Scenario>& runs,
                                  const Bands& bands, std::vector<RunTrace>* traces);

// The metrics of one run, and its alpha and e_x every kTraceStride-th row
// (with their times when t is given).
RunMetrics TraceRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const Bands& bands,
                    std::vector<float>* alpha, std::vector<float>* e_x, std::vector<float>* t = nullptr);

struct SampleRun {
  int sample = 0;
  std::vector<std::pair<int, double>> drawn;  // robot parameters of the sample, drifted ones as the run had them
  int delay = 0;                              // the sensors' delay of the run, samples
  std::uint64_t noise_seed = 0;
  RunMetrics metrics;
  std::vector<float> alpha, e_x;  // every kTraceStride-th row, for the envelopes
};

struct ScenarioRobustness {
  std::string scenario;
  std::vector<SampleRun> runs;  // by sample index
  std::vector<float> t;        // times of the kept rows
  std::vector<float> nominal_alpha, nominal_e_x;
};

// What `robustness:` (else the last tuning stage's cost) asks: its scenarios
// and requirements.
CostSpec RobustnessCriteria(const Job& job);

// The memory rank 0 keeps for one plant sample over the criteria's
// scenarios: each run's metrics, drawn parameters and its envelope trace
// (alpha and e_x as floats, one row in ten), plus the run's share of
// samples.csv. robustness refuses --samples beyond kMaxRobustnessBytes of it.
double KeptBytesPerSample(const Job& job, const CostSpec& criteria);
inline constexpr double kMaxRobustnessBytes = 8.0 * (1 << 30);

// On ranks other than 0 of an MPI job the runs are evaluated but not kept.
std::vector<ScenarioRobustness> RunRobustness(const Job& job, const Gains& gains, const CostSpec& criteria,
                                              const RobustnessOptions& options);

}  // namespace twbmr
