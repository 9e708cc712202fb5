#include "verify/robustness.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "base/interrupt.h"
#include "base/progress.h"
#include "batch/batch_evaluator.h"
#include "batch/processes.h"
#include "batch/run_codec.h"
#include "core/lanes.h"
#include "core/simulator.h"

namespace twbmr {

namespace {

// alpha and e_x (and t) of every lane every kTraceStride-th row.
class TraceSink final : public LaneSink {
 public:
  explicit TraceSink(std::vector<RunTrace>* traces) : traces_(traces) {}
  unsigned OnRow(const LaneRows& rows, const LaneProgress&) override {
    for (std::size_t i = 0; i < traces_->size(); ++i) {
      if (!(rows.active >> i & 1u)) continue;
      RunTrace& tr = (*traces_)[i];
      tr.alpha.push_back(static_cast<float>(rows.s[kAlpha][i]));
      tr.e_x.push_back(static_cast<float>(rows.e_x[i]));
      tr.t.push_back(static_cast<float>(rows.t));
    }
    return 0;
  }

 private:
  std::vector<RunTrace>* traces_;
};

}  // namespace

std::vector<RunMetrics> TraceRuns(const PlantParams& nominal, const Gains& gains, const std::vector<Scenario>& runs,
                                  const Bands& bands, std::vector<RunTrace>* traces) {
  std::vector<LaneRun> lanes;
  for (const Scenario& sc : runs) lanes.push_back({&sc, &gains});
  traces->assign(runs.size(), RunTrace{});
  TraceSink sink(traces);
  LaneBatchOptions options;
  options.bands = &bands;
  options.row_stride = kTraceStride;
  options.sink = &sink;
  const std::vector<LaneResult> results = RunBatch(nominal, lanes, options);
  std::vector<RunMetrics> metrics;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    metrics.push_back(FinishMetrics(results[i].sums, runs[i].duration, results[i].summary.outcome));
  }
  return metrics;
}

RunMetrics TraceRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const Bands& bands,
                    std::vector<float>* alpha, std::vector<float>* e_x, std::vector<float>* t) {
  std::vector<RunTrace> traces;
  const RunMetrics m = TraceRuns(nominal, gains, {sc}, bands, &traces).front();
  *alpha = std::move(traces.front().alpha);
  *e_x = std::move(traces.front().e_x);
  if (t) *t = std::move(traces.front().t);
  return m;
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
  std::vector<PlantDraw> drawn(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) drawn[j] = DrawParameters(u, job.plant, j, Stream::kVerification);  // cheap; checked by the caller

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
  // keeps as many rows as the nominal one, a fallen run fewer. A task is a
  // lane batch: consecutive samples of one scenario.
  int max_rows = 0;
  for (const ScenarioRobustness& r : results) max_rows = std::max(max_rows, static_cast<int>(r.t.size()));
  const int run_width = kMetricsWidth + 1 + max_rows;
  const int lanes = Lanes();
  struct Batch {
    int scenario, first, count;  // samples [first, first + count)
  };
  std::vector<Batch> batches;
  for (int s = 0; s < static_cast<int>(results.size()); ++s) {
    for (int j = 0; j < n; j += lanes) batches.push_back({s, j, std::min(lanes, n - j)});
  }
  const std::unique_ptr<BatchEvaluator> evaluator = MakeEvaluator(options.threads);
  // In chunks: between two, the progress line and the (agreed) decision to stop.
  const int chunk = std::max(256 / lanes, 8 * evaluator->workers());
  ProgressLine progress(options.progress && IsRootProcess(), "robustness", "runs", total);
  const int width = lanes * run_width;
  for (int begin = 0; begin < static_cast<int>(batches.size()) && !AgreeStop(); begin += chunk) {
    const int count = std::min(chunk, static_cast<int>(batches.size()) - begin);
    std::vector<double> rows;
    try {
      rows = evaluator->Map(count, width, [&](int k, double* out) {
        const Batch& b = batches[static_cast<std::size_t>(begin + k)];
        const Scenario& base = *job.FindScenario(results[static_cast<std::size_t>(b.scenario)].scenario);
        std::vector<Scenario> runs;
        for (int j = b.first; j < b.first + b.count; ++j) runs.push_back(SampleScenario(base, drawn[j], j, Stream::kVerification));
        std::vector<RunTrace> traces;
        const std::vector<RunMetrics> metrics = TraceRuns(job.plant, gains, runs, criteria.bands, &traces);
        for (int i = 0; i < b.count; ++i) {
          double* run_out = out + static_cast<std::ptrdiff_t>(i) * run_width;
          EncodeMetrics(metrics[static_cast<std::size_t>(i)], run_out);
          EncodeTracePair(traces[static_cast<std::size_t>(i)].alpha, traces[static_cast<std::size_t>(i)].e_x, max_rows,
                          run_out + kMetricsWidth);
        }
      });
    } catch (const RunInterrupted&) {
      break;  // a signal cut the chunk (on every rank alike): the caller writes nothing
    }
    // Only rank 0 of an MPI job summarises and writes: the others keep nothing.
    int done = 0;
    for (int k = 0; k < count; ++k) {
      const Batch& b = batches[static_cast<std::size_t>(begin + k)];
      done += b.count;
      if (!IsRootProcess()) continue;
      ScenarioRobustness& r = results[static_cast<std::size_t>(b.scenario)];
      for (int i = 0; i < b.count; ++i) {
        const int j = b.first + i;
        SampleRun& run = r.runs[static_cast<std::size_t>(j)];
        const double* row = rows.data() + static_cast<std::size_t>(k) * width + static_cast<std::size_t>(i) * run_width;
        run.sample = j;
        const Scenario sampled = SampleScenario(*job.FindScenario(r.scenario), drawn[j], j, Stream::kVerification);
        run.drawn = RealizedParameters(u, drawn[j], sampled);
        run.delay = sampled.sensors.delay;
        run.noise_seed = sampled.sensors.seed;
        run.metrics = DecodeMetrics(row);
        DecodeTracePair(row + kMetricsWidth, &run.alpha, &run.e_x);
      }
    }
    progress.Add(done);
  }

  progress.Finish();
  return results;
}

}  // namespace twbmr
