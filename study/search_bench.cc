#include "study/search_bench.h"

#include "study/search_strategy.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/statistics.h"
#include "base/interrupt.h"
#include "io/atomic_file.h"
#include "io/job_reader.h"
#include "io/job_selection.h"
#include "report/gnuplot.h"
#include "tuner/stage_outcome.h"
#include "tuner/stage_variants.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

// One stage to search: a job's stage, with a requirement made hard at a bound.
struct Problem {
  std::string name;
  Job job;
  StageSpec stage;
  std::string bound_metric;  // empty: the stage as it is
  double bound = 0;
  long budget = 0;           // evaluations per run
};

struct BenchSpec {
  std::vector<unsigned long> seeds;
  std::vector<Problem> problems;
  std::vector<Strategy> strategies;
};

std::string Relative(const std::string& file, const std::string& path) {
  return (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
}

Problem ReadProblem(MapReader r) {
  Problem p;
  std::string job, identified, stage;
  if (!r.Read("name", &p.name)) r.FailMissing("name");
  if (!r.Read("job", &job)) r.FailMissing("job");
  r.Read("identified", &identified);
  if (!r.Read("stage", &stage)) r.FailMissing("stage");
  for (const auto& [key, path] : {std::pair<const char*, std::string>{"job", job}, {"identified", identified}}) {
    if (!path.empty() && !std::filesystem::exists(Relative(r.file(), path))) {
      r.Fail(key, "no such file: " + Relative(r.file(), path));
    }
  }
  p.job = LoadJob(Relative(r.file(), job), "", identified.empty() ? "" : Relative(r.file(), identified));
  const StageSpec* found = FindStage(p.job, stage);
  if (!found) r.Fail("stage", "no tuning stage named '" + stage + "' in " + job + " (it has: " + StageNames(p.job) + ")");
  p.stage = *found;
  if (r.Has("bound")) {
    MapReader b = r.Map("bound");
    const std::vector<std::string> keys = b.Keys();
    if (keys.size() != 1 || !IsMetricName(keys.front())) b.Fail("", "expected one metric and its bound, e.g. {overshoot_alpha: 0.4}");
    p.bound_metric = keys.front();
    b.Read(p.bound_metric, &p.bound);
    b.Finish();
    p.stage = WithHardBound(p.stage, p.bound_metric, p.bound);
  }
  p.budget = StageBudget(p.stage);  // the stage's own budget unless given
  int budget = 0;
  if (r.Read("budget", &budget)) {
    if (budget < 100) r.Fail("budget", fmt::format("must be >= 100 evaluations, got {}", budget));
    p.budget = budget;
  }
  r.Finish();
  return p;
}

BenchSpec ReadBench(const std::string& path) {
  MapReader root(LoadYamlFile(path), "", path);
  BenchSpec b;
  const YAML::Node seeds = root.Node("seeds");
  if (!seeds.IsSequence() || seeds.size() == 0) root.Fail("seeds", "expected a non-empty list of seeds");
  for (const YAML::Node& s : seeds) {
    std::uint64_t seed = 0;
    if (!s.IsScalar() || !ParseUint64(s.Scalar(), &seed)) {
      throw InputError(Where(path, s) + ": seeds: expected whole numbers from 0 to 18446744073709551615, got " + Describe(s));
    }
    b.seeds.push_back(seed);
  }
  // Read by twbmr sweep (study/search_strategy.h: SweepDefaultStrategy).
  std::string sweep_strategy;
  root.Read("sweep_strategy", &sweep_strategy);
  for (const char* key : {"problems", "strategies"}) {
    const YAML::Node list = root.Node(key);
    if (!list.IsSequence() || list.size() == 0) root.Fail(key, "expected a non-empty list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      MapReader item(list[i], root.KeyPath(fmt::format("{}[{}]", key, i)), path);
      if (std::string(key) == "problems") {
        b.problems.push_back(ReadProblem(item));
      } else {
        b.strategies.push_back(ReadStrategy(item));
      }
    }
  }
  root.Finish();
  return b;
}

struct Run {
  double cost = 0, settle = 0, swept = 0, seconds = 0;
  long evaluations = 0;
  bool up = true;
  std::vector<double> best_so_far;  // after each evaluation, in the order the search made them
};

Run RunOnce(const Problem& p, const Strategy& s, unsigned long seed, int threads, bool progress) {
  Job job = p.job;
  job.tuning->seed = seed;
  job.tuning->stages = {Posed(p.stage, s, p.budget)};
  Run run;
  TuneOptions o;
  o.threads = threads;
  o.seed = seed;
  o.progress = progress;
  o.on_batch = [&](const std::vector<Evaluation>& batch) {
    for (const Evaluation& e : batch) {
      const double last = run.best_so_far.empty() ? std::numeric_limits<double>::infinity() : run.best_so_far.back();
      run.best_so_far.push_back(std::min(last, e.cost));
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const TuneResult r = Tune(job, *job.tuning, o);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cost = r.final_cost;
  run.evaluations = r.evaluations;
  const StageOutcome outcome = MeasureOnStage(job, job.tuning->stages[0].cost, r.best_set, p.bound_metric);
  run.up = outcome.up;
  run.settle = outcome.settle;
  run.swept = outcome.swept;
  return run;
}

std::string ConvergenceScript(const BenchSpec& b, const Problem& p) {
  std::string s = GnuplotPreamble() + GnuplotOutput("convergence_" + FileStem(p.name) + ".png");
  s += fmt::format("set logscale y\nset xlabel 'evaluations'\nset ylabel 'best stage cost (median over {} seeds)'\n"
                   "set title {}\nset key top right\nplot ",
                   b.seeds.size(), GnuplotQuote(fmt::format("{}: equal budgets of {} evaluations", p.name, p.budget)));
  for (std::size_t i = 0; i < b.strategies.size(); ++i) {
    const std::string strategy = GnuplotQuote(b.strategies[i].name);
    s += fmt::format("{}'convergence.csv' using (strcol(1) eq {} && strcol(2) eq {} ? $3 : 1/0):4 with lines lw 2 "
                     "title {}",
                     i ? ", " : "", GnuplotQuote(p.name), strategy, strategy);
  }
  return s + "\n";
}

}  // namespace

// Keeps the items named (all when none is); an unknown name is bad input.
template <class T>
std::vector<T> Only(std::vector<T> items, const std::vector<std::string>& names, const std::string& file, const char* what) {
  if (names.empty()) return items;
  std::vector<T> kept;
  for (const std::string& n : names) {
    const auto it = std::find_if(items.begin(), items.end(), [&](const T& i) { return i.name == n; });
    if (it == items.end()) throw InputError(fmt::format("{}: {}: none named '{}'", file, what, n));
    kept.push_back(*it);
  }
  return kept;
}

int RunSearchBench(const std::string& file, const std::string& out, int threads, bool progress,
                   const std::vector<std::string>& problems, const std::vector<std::string>& strategies) {
  BenchSpec b = ReadBench(file);
  b.problems = Only(b.problems, problems, file, "problems");
  b.strategies = Only(b.strategies, strategies, file, "strategies");
  MakeDirectories(out, "output");
  InstallInterruptHandlers();
  fmt::memory_buffer runs_csv, curve_csv, summary_csv, table;
  fmt::format_to(std::back_inserter(runs_csv),
                 "problem,strategy,seed,evaluations,cost,stays_up,settle_all,bound_metric,bound_value,seconds\n");
  fmt::format_to(std::back_inserter(curve_csv), "problem,strategy,evaluation,median_best_cost\n");
  fmt::format_to(std::back_inserter(summary_csv),
                 "problem,strategy,runs,median_cost,min_cost,max_cost,median_settle_all,min_settle_all,max_settle_all,"
                 "runs_within_bound\n");
  for (const Problem& p : b.problems) {
    for (const Strategy& s : b.strategies) {
      std::vector<Run> runs;
      for (unsigned long seed : b.seeds) {
        if (Interrupted()) break;
        Run run = RunOnce(p, s, seed, threads, progress);
        if (Interrupted()) break;  // a run cut short is not a result; the finished ones are written below
        runs.push_back(std::move(run));
        const Run& r = runs.back();
        fmt::format_to(std::back_inserter(runs_csv), "{},{},{},{},{},{},{},{},{},{:.2f}\n", p.name, s.name, seed,
                       r.evaluations, r.cost, r.up ? 1 : 0, r.settle, p.bound_metric, r.swept, r.seconds);
      }
      if (runs.empty()) break;
      std::vector<double> costs, settles;
      int within = 0;
      for (const Run& r : runs) {
        costs.push_back(r.cost);
        settles.push_back(r.settle);
        within += r.up && (p.bound_metric.empty() || r.swept <= p.bound) ? 1 : 0;
      }
      const std::size_t n = std::min_element(runs.begin(), runs.end(), [](const Run& a, const Run& c) {
                              return a.best_so_far.size() < c.best_so_far.size();
                            })->best_so_far.size();
      for (std::size_t e = 0; e < n; e += std::max<std::size_t>(1, n / 400)) {
        std::vector<double> at;
        for (const Run& r : runs) at.push_back(r.best_so_far[e]);
        fmt::format_to(std::back_inserter(curve_csv), "{},{},{},{}\n", p.name, s.name, e + 1, Median(at));
      }
      const auto [cmin, cmax] = std::minmax_element(costs.begin(), costs.end());
      const auto [smin, smax] = std::minmax_element(settles.begin(), settles.end());
      fmt::format_to(std::back_inserter(summary_csv), "{},{},{},{},{},{},{},{},{},{}\n", p.name, s.name, runs.size(),
                     Median(costs), *cmin, *cmax, Median(settles), *smin, *smax, within);
      const std::string line = fmt::format("{:<16} {:<22} cost median {:9.4f} [{:9.4f}, {:9.4f}]  settle median {:.3f} s "
                                           "[{:.3f}, {:.3f}]  within bound {}/{}\n",
                                           p.name, s.name, Median(costs), *cmin, *cmax, Median(settles), *smin, *smax,
                                           within, runs.size());
      fmt::format_to(std::back_inserter(table), "{}", line);
      std::cout << line << std::flush;
    }
  }
  WriteFileAtomically(out + "/runs.csv", fmt::to_string(runs_csv));
  WriteFileAtomically(out + "/convergence.csv", fmt::to_string(curve_csv));
  WriteFileAtomically(out + "/summary.csv", fmt::to_string(summary_csv));
  for (const Problem& p : b.problems) RunGnuplot(out, ConvergenceScript(b, p));
  return Interrupted() ? InterruptExitStatus() : 0;
}

}  // namespace twbmr
