#include "verify/robustness.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "base/interrupt.h"
#include "base/progress.h"
#include "batch/batch_evaluator.h"
#include "batch/processes.h"
#include "batch/run_codec.h"
#include "core/simulator.h"

namespace twbmr {

// The metrics of one run, and its alpha and e_x every kTraceStride-th row.
RunMetrics TraceRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const Bands& bands,
                    std::vector<float>* alpha, std::vector<float>* e_x, std::vector<float>* t) {
  MetricsAccumulator acc(sc, bands);
  const RunSummary summary = Simulate(nominal, gains, sc, [&](const Sample& row) {
    acc.Observe(row);
    if (row.k % kTraceStride == 0) {
      alpha->push_back(static_cast<float>(row.s[kAlpha]));
      e_x->push_back(static_cast<float>(row.control.e_x));
      if (t) t->push_back(static_cast<float>(row.t));
    }
    return true;
  });
  return acc.Current(&summary);
}

CostSpec RobustnessCriteria(const Job& job) {
  if (job.robustness) return *job.robustness;
  if (job.tuning && !job.tuning->stages.empty()) return job.tuning->stages.back().cost;
  CostSpec all;
  for (const Scenario& sc : job.scenarios) all.scenarios.push_back(sc.name);
  return all;
}

double KeptBytesPerSample(const Job& job, const CostSpec& criteria) {
  const std::size_t params = job.uncertainty ? DrawnParameterList(*job.uncertainty).size() : 0;
  // A row of samples.csv: each parameter and metric to 17 digits.
  const double csv_row = 20.0 * (static_cast<double>(params + MetricNames().size()) + 4);
  double bytes = 0;
  for (const std::string& name : criteria.scenarios) {
    const Scenario& sc = *job.FindScenario(name);
    const double rows = std::floor(std::round(sc.duration / sc.controller.Ts) / kTraceStride) + 1;
    bytes += sizeof(SampleRun) + 2 * sizeof(float) * rows + sizeof(std::pair<int, double>) * params + csv_row;
  }
  return bytes;
}

std::vector<ScenarioRobustness> RunRobustness(const Job& job, const Gains& gains, const CostSpec& criteria,
                                              const RobustnessOptions& options) {
  Uncertainty u = *job.uncertainty;
  u.seed = options.seed;
  const int n = options.samples > 0 ? options.samples : u.samples;
  std::vector<std::vector<std::pair<int, double>>> drawn(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) drawn[j] = DrawParameters(u, job.plant, j);  // cheap; checked by the caller

  std::vector<ScenarioRobustness> results;
  for (const std::string& name : criteria.scenarios) {
    ScenarioRobustness r;
    r.scenario = name;
    r.runs.resize(static_cast<std::size_t>(n));
    TraceRun(job.plant, gains, *job.FindScenario(name), criteria.bands, &r.nominal_alpha, &r.nominal_e_x, &r.t);
    results.push_back(std::move(r));
  }
  const int total = n * static_cast<int>(results.size());
  // Each run comes back as a row of doubles, its metrics and its kept trace
  // (runs may be evaluated on other ranks of an MPI job). A completed run
  // keeps as many rows as the nominal one, a fallen run fewer.
  int max_rows = 0;
  for (const ScenarioRobustness& r : results) max_rows = std::max(max_rows, static_cast<int>(r.t.size()));
  const int width = kMetricsWidth + 1 + max_rows;
  const std::unique_ptr<BatchEvaluator> evaluator = MakeEvaluator(options.threads);
  // In chunks: between two, the progress line and the (agreed) decision to stop.
  const int chunk = std::max(256, 8 * evaluator->workers());
  ProgressLine progress(options.progress && IsRootProcess(), "robustness", "runs", total);
  for (int begin = 0; begin < total && !AgreeStop(); begin += chunk) {
    const int count = std::min(chunk, total - begin);
    std::vector<double> rows;
    try {
      rows = evaluator->Map(count, width, [&](int k, double* out) {
        const int i = begin + k;
        const int j = i % n;
        const Scenario sc = SampleScenario(*job.FindScenario(results[static_cast<std::size_t>(i / n)].scenario), drawn[j], j);
        std::vector<float> alpha, e_x;
        EncodeMetrics(TraceRun(job.plant, gains, sc, criteria.bands, &alpha, &e_x), out);
        EncodeTracePair(alpha, e_x, max_rows, out + kMetricsWidth);
      });
    } catch (const RunInterrupted&) {
      break;  // a signal cut the chunk (on every rank alike): the caller writes nothing
    }
    // Only rank 0 of an MPI job summarises and writes: the others keep nothing.
    for (int k = 0; k < count && IsRootProcess(); ++k) {
      const int i = begin + k, j = i % n;
      ScenarioRobustness& r = results[static_cast<std::size_t>(i / n)];
      SampleRun& run = r.runs[static_cast<std::size_t>(j)];
      const double* row = rows.data() + static_cast<std::size_t>(k) * width;
      run.sample = j;
      run.drawn = drawn[j];
      run.noise_seed = SampleScenario(*job.FindScenario(r.scenario), drawn[j], j).sensors.seed;
      run.metrics = DecodeMetrics(row);
      DecodeTracePair(row + kMetricsWidth, &run.alpha, &run.e_x);
    }
    progress.Add(count);
  }

  progress.Finish();
  return results;
}

}  // namespace twbmr
