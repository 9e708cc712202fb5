#include "study/compare.h"

#include <algorithm>
#include <iostream>
#include <iterator>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/statistics.h"
#include "base/two_samples.h"
#include "io/file_hash.h"
#include "io/job_reader.h"
#include "objectives/metrics.h"
#include "study/tune_seeds.h"

namespace twbmr {
namespace {

// Resamples of the bootstrap, and its generator's seed: the same table for
// the same runs.
constexpr int kResamples = 4000;
constexpr std::uint64_t kBootstrapSeed = 1;

ControllerType ParseType(const std::string& type) {
  ControllerType t{};
  if (ParseControllerType(type, &t)) return t;
  throw InputError(fmt::format("--controllers: unknown controller '{}' (ftsmc or hsmc)", type));
}

// The comparison scenarios: those named, else the job's compare* that run
// the job's own controller.
std::vector<std::string> ComparedScenarios(const Job& job, const std::vector<std::string>& named) {
  if (!named.empty()) {
    for (const std::string& n : named) {
      if (!job.FindScenario(n)) throw InputError(fmt::format("--scenarios: the job {} has no scenario '{}'", job.file, n));
    }
    return named;
  }
  std::vector<std::string> out;
  for (const Scenario& sc : job.scenarios) {
    if (sc.name.rfind("compare", 0) == 0 && sc.controller.type == job.controller.type) out.push_back(sc.name);
  }
  if (out.empty()) throw InputError(job.file + ": no scenario named compare* runs the job's controller; name them with --scenarios");
  return out;
}

CompareCell Summarise(std::vector<double> values) {
  CompareCell c;
  c.values = std::move(values);
  c.median = Median(c.values);
  std::tie(c.low, c.high) = BootstrapMedianInterval(c.values, kResamples, kBootstrapSeed);
  return c;
}

}  // namespace

Job AsController(const Job& job, const std::string& type) {
  Job out = job;
  const ControllerType t = ParseType(type);
  for (Scenario& sc : out.scenarios) {
    if (sc.controller.type == job.controller.type) sc.controller.type = t;
  }
  out.controller.type = t;
  if (t != ControllerType::kHsmc) return out;
  const int terminal[] = {GainIndex("c2"), GainIndex("c4")};
  std::array<double, kNumGains> g = out.gains->ToArray();
  for (int i : terminal) g[static_cast<std::size_t>(i)] = 0;
  out.gains = Gains::FromArray(g);
  for (StageSpec& stage : out.tuning->stages) {
    stage.free.erase(std::remove_if(stage.free.begin(), stage.free.end(),
                                    [&](const GainBound& b) { return b.gain_index == terminal[0] || b.gain_index == terminal[1]; }),
                     stage.free.end());
    for (int i : terminal) stage.hold.push_back({i, 0.0});
  }
  return out;
}

CompareResult CompareControllers(const CompareSpec& spec) {
  if (spec.controllers.size() < 2) throw InputError("--controllers: name at least two controllers, e.g. ftsmc,hsmc");
  const Job job = LoadJob(spec.job);
  if (!job.tuning || !job.gains) throw InputError(spec.job + ": a comparison tunes the job: it needs tuning: and gains:");
  const std::vector<std::string> scenarios = ComparedScenarios(job, spec.scenarios);
  CompareResult result;
  result.controllers = spec.controllers;
  result.rows.push_back({"cost", {}});
  for (const std::string& sc : scenarios) {
    for (const std::string& m : kComparedMetrics) result.rows.push_back({sc + "." + m, {}});
  }
  const std::string hash = HashFile(spec.job);
  for (const std::string& type : spec.controllers) {
    const Job as = AsController(job, type);
    TuneFolderSpec one;
    one.job = spec.job;
    one.out = spec.out + "/" + type;
    one.threads = spec.threads;
    one.seed = spec.seed;
    one.quiet = spec.quiet;
    if (!spec.quiet) std::cout << fmt::format("controller {}:\n", type);
    const std::vector<SeedRow> rows = TuneEachSeed(as, hash + ":" + type, one, spec.seeds);
    if (result.seeds.empty()) {
      for (const SeedRow& r : rows) result.seeds.push_back(r.seed);
    }
    std::vector<std::vector<double>> values(result.rows.size());
    for (const SeedRow& r : rows) {
      if (r.outcome.result.interrupted) {
        result.interrupted = true;
        return result;
      }
      values[0].push_back(r.outcome.result.final_cost);
      std::size_t row = 1;
      for (const std::string& sc : scenarios) {
        const RunMetrics m = EvaluateScenario(r.outcome.tuned.plant, r.outcome.result.best, *r.outcome.tuned.FindScenario(sc));
        for (const std::string& name : kComparedMetrics) values[row++].push_back(ReportedMetric(m, name));
      }
    }
    for (std::size_t i = 0; i < values.size(); ++i) result.rows[i].cells.push_back(Summarise(values[i]));
  }
  for (CompareRow& row : result.rows) {
    const MannWhitney mw = MannWhitneyU(row.cells[0].values, row.cells[1].values);
    row.u = mw.u, row.p = mw.p, row.exact = mw.exact;
  }
  return result;
}

std::string FormatCompareCsv(const CompareResult& r) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "controller,seed");
  for (const CompareRow& row : r.rows) fmt::format_to(o, ",{}", row.metric);
  fmt::format_to(o, "\n");
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    for (std::size_t s = 0; s < r.seeds.size(); ++s) {
      fmt::format_to(o, "{},{}", r.controllers[c], r.seeds[s]);
      for (const CompareRow& row : r.rows) fmt::format_to(o, ",{}", row.cells[c].values[s]);
      fmt::format_to(o, "\n");
    }
  }
  return fmt::to_string(out);
}

CompareStudy ToCompareStudy(const CompareResult& r, const std::string& job) {
  CompareStudy s;
  s.job = job;
  s.controllers = r.controllers;
  s.seed_list = r.seeds;
  s.seeds = static_cast<int>(r.seeds.size());
  for (const CompareRow& row : r.rows) {
    CompareStudy::Row out;
    out.metric = row.metric;
    for (std::size_t c = 0; c < r.controllers.size(); ++c) {
      out.cells.push_back({r.controllers[c], row.cells[c].median, row.cells[c].low, row.cells[c].high});
    }
    out.u = row.u, out.p = row.p, out.exact = row.exact;
    s.rows.push_back(out);
  }
  return s;
}

std::string FormatCompareMarkdown(const CompareResult& r) {
  std::string s = "| metric |";
  for (const std::string& c : r.controllers) s += fmt::format(" {}: median [95 % interval] |", c);
  s += fmt::format(" U ({} vs {}) | p |\n|---|", r.controllers[0], r.controllers[1]);
  for (std::size_t c = 0; c < r.controllers.size(); ++c) s += "---:|";
  s += "---:|---:|\n";
  for (const CompareRow& row : r.rows) {
    s += "| " + row.metric + " |";
    for (const CompareCell& c : row.cells) s += fmt::format(" {:.4g} [{:.4g}, {:.4g}] |", c.median, c.low, c.high);
    s += fmt::format(" {:.4g} | {:.3g}{} |\n", row.u, row.p, row.exact ? " (exact)" : "");
  }
  s += fmt::format("\n{} seeds each ({} to {}); a p below 0.05 says the two controllers' values differ beyond what the "
                   "seeds' spread explains.\n",
                   r.seeds.size(), r.seeds.front(), r.seeds.back());
  return s;
}

}  // namespace twbmr
