#include "tuner/result_files.h"

#include <cstdint>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <nlopt.hpp>

namespace twbmr {

std::string HashFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c; in.get(c);) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

std::string FormatGainsMap(const Gains& g) {
  const std::array<double, kNumGains> a = g.ToArray();
  std::string s = "{";
  for (int i = 0; i < kNumGains; ++i) s += fmt::format("{}{}: {}", i ? ", " : "", kGainNames[i], a[i]);
  return s + "}";
}

std::string FormatGainsYaml(const TuneResult& r, const Provenance& p, const Job& job,
                            const std::vector<RunMetrics>& metrics) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "# Gain set tuned by twbmr tune{}.\n", r.interrupted ? " (INTERRUPTED: best so far)" : "");
  fmt::format_to(o, "gains: {}\n", FormatGainsMap(r.best));
  fmt::format_to(o, "start_gains: {}\n", FormatGainsMap(r.start));
  fmt::format_to(o, "cost: {}\n", r.final_cost);
  fmt::format_to(o, "interrupted: {}\n", r.interrupted ? "true" : "false");
  fmt::format_to(o, "evaluations: {}\n", r.evaluations);
  fmt::format_to(o, "seed: {}\n", p.seed);
  fmt::format_to(o, "job: {}\njob_hash: {}\n", p.job_file, p.job_hash);
  fmt::format_to(o, "versions: {{twbmr: {}, nlopt: {}.{}.{}}}\n", TWBMR_VERSION, nlopt::version_major(),
                 nlopt::version_minor(), nlopt::version_bugfix());
  fmt::format_to(o, "stages:\n");
  for (const StageResult& s : r.stages) {
    fmt::format_to(o, "  - {{name: {}, cost: {}, evaluations: {}, best_start: {}, termination: [{}]}}\n", s.name,
                   s.cost, s.evaluations, s.best_start, fmt::join(s.terminations, ", "));
  }
  fmt::format_to(o, "metrics:\n");
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    fmt::format_to(o, "  {}: {{outcome: {}", job.scenarios[i].name, OutcomeName(metrics[i].outcome));
    for (const std::string& name : MetricNames()) fmt::format_to(o, ", {}: {}", name, MetricByName(metrics[i], name));
    fmt::format_to(o, "}}\n");
  }
  return fmt::to_string(out);
}

std::string FormatHistoryCsv(const TuneResult& r) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "evaluation,stage,start,cost,best_so_far,outcome\n");
  double best = std::numeric_limits<double>::infinity();
  int last_stage = -1;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const HistoryRow& h = r.history[i];
    if (h.stage != last_stage) best = std::numeric_limits<double>::infinity();
    last_stage = h.stage;
    best = std::min(best, h.cost);
    fmt::format_to(o, "{},{},{},{},{},{}\n", i, r.stages[h.stage].name, h.start, h.cost, best, h.outcome);
  }
  return fmt::to_string(out);
}

}  // namespace twbmr
