#include "study/tune_seeds.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "base/statistics.h"
#include "io/atomic_file.h"
#include "io/job_reader.h"
#include "objectives/metrics.h"
#include "report/report.h"
#include "tuner/checkpoint.h"

namespace twbmr {
namespace {

std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The metrics the last stage's cost reads: its terms' and requirements'.
std::vector<std::string> CostMetrics(const CostSpec& cost) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& m) {
    if (std::find(names.begin(), names.end(), m) == names.end()) names.push_back(m);
  };
  for (const CostTerm& t : cost.terms) add(t.metric);
  for (const Requirement& r : cost.requirements) add(r.metric);
  return names;
}

// A seed's folder holding a checkpoint of this job and seed: the tuning
// continues from it (an interrupted study resumes; a finished one replays its
// evaluations, the same result without simulating them again).
bool Resumable(const std::string& dir, const std::string& job_hash, unsigned long long seed) {
  try {
    ReadCheckpoint(dir + "/checkpoint.csv", job_hash, seed);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

std::vector<SeedRow> TuneEachSeed(const Job& job, const std::string& job_hash, const TuneFolderSpec& spec, int seeds) {
  const unsigned long long base = spec.seed.empty() ? job.tuning->seed : ParseSeedOption(spec.seed);
  const std::string out = spec.out.empty() ? "tune_out" : spec.out;
  std::vector<SeedRow> rows;
  for (int k = 0; k < seeds; ++k) {
    SeedRow row;
    row.seed = base + static_cast<unsigned long long>(k);
    TuneFolderSpec one = spec;
    one.seeds = 1;
    one.seed = std::to_string(row.seed);
    one.out = fmt::format("{}/seeds/seed_{}", out, row.seed);
    one.no_report = true;
    if (Resumable(one.out, job_hash, row.seed)) one.resume = one.out, one.out.clear();
    if (!spec.quiet) std::cout << fmt::format("seed {} ({} of {}):\n", row.seed, k + 1, seeds);
    TuneJobIntoFolder(job, job_hash, one, &row.outcome);
    const bool interrupted = row.outcome.result.interrupted;
    rows.push_back(std::move(row));
    if (interrupted) break;
  }
  return rows;
}

std::size_t BestSeed(const std::vector<SeedRow>& rows) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].outcome.result.final_cost < rows[best].outcome.result.final_cost) best = i;
  }
  return best;
}

std::string FormatSeedsCsv(const Job& job, const std::vector<SeedRow>& rows) {
  const CostSpec& cost = job.tuning->stages.back().cost;
  const std::vector<std::string> metrics = CostMetrics(cost);
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "seed,final_cost,is_best");
  for (const StageSpec& s : job.tuning->stages) fmt::format_to(o, ",cost_{}", s.name);
  for (const std::string& sc : cost.scenarios) {
    for (const std::string& m : metrics) fmt::format_to(o, ",{}.{}", sc, m);
  }
  fmt::format_to(o, "\n");
  const std::size_t best = BestSeed(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TuneOutcome& t = rows[i].outcome;
    fmt::format_to(o, "{},{},{}", rows[i].seed, t.result.final_cost, i == best ? 1 : 0);
    for (std::size_t s = 0; s < job.tuning->stages.size(); ++s) {
      fmt::format_to(o, ",{}", s < t.result.stages.size() ? t.result.stages[s].cost : NAN);
    }
    for (const std::string& sc : cost.scenarios) {
      const auto at = std::find(t.names.begin(), t.names.end(), sc);
      for (const std::string& m : metrics) {
        const bool has = at != t.names.end() && !t.metrics.empty();
        fmt::format_to(o, ",{}", has ? ReportedMetric(t.metrics[static_cast<std::size_t>(at - t.names.begin())], m) : NAN);
      }
    }
    fmt::format_to(o, "\n");
  }
  return fmt::to_string(out);
}

std::string FormatSeedsTable(const std::vector<SeedRow>& rows) {
  std::vector<double> costs;
  for (const SeedRow& r : rows) costs.push_back(r.outcome.result.final_cost);
  const double best = *std::min_element(costs.begin(), costs.end());
  std::string s = "| seed | final cost | above the best |\n|---:|---:|---:|\n";
  for (const SeedRow& r : rows) {
    const double c = r.outcome.result.final_cost;
    s += fmt::format("| {} | {:.6g} | {:.1f} % |\n", r.seed, c, 100 * (c / best - 1));
  }
  const double worst = *std::max_element(costs.begin(), costs.end());
  s += fmt::format("\n{} seeds: best {:.6g}, median {:.6g}, worst {:.6g}; the worst is {:.1f} % above the best\n",
                   rows.size(), best, Median(costs), worst, 100 * (worst / best - 1));
  return s;
}

int TuneSeeds(const Job& job, const std::string& job_hash, const TuneFolderSpec& spec) {
  if (!spec.resume.empty()) throw InputError("--seeds: give it without --resume: a study continues each seed's folder by itself");
  if (!job.tuning) throw InputError(job.file + ": tuning: missing; the job has nothing to tune");
  const std::vector<SeedRow> rows = TuneEachSeed(job, job_hash, spec, spec.seeds);
  const std::string out = spec.out.empty() ? "tune_out" : spec.out;
  const std::size_t best = BestSeed(rows);
  const std::string from = fmt::format("{}/seeds/seed_{}", out, rows[best].seed);
  for (const char* file : {"gains.yaml", "history.csv", "starts.csv"}) {
    WriteFileAtomically(out + "/" + file, ReadWhole(from + "/" + file));
  }
  WriteFileAtomically(out + "/seeds.csv", FormatSeedsCsv(job, rows));
  const TuneOutcome& b = rows[best].outcome;
  if (!spec.no_report && !b.result.interrupted) {
    WriteReport(b.tuned, b.result.best, RecordNominalRuns(b.tuned, b.result.best),
                {out, out + "/gains.yaml", out + "/history.csv", std::nullopt, std::nullopt, ReportProcesses(spec)});
  }
  std::cout << FormatSeedsTable(rows)
            << fmt::format("the best, seed {}, is {}/gains.yaml; every seed's final cost and metrics: {}/seeds.csv\n",
                           rows[best].seed, out, out);
  // A stop ends the study wherever it came; else the kept set's own status.
  for (const SeedRow& row : rows) {
    if (row.outcome.result.interrupted) return row.outcome.status;
  }
  return b.status;
}

}  // namespace twbmr
