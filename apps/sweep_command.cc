// twbmr sweep JOB --stage NAME (--requirement METRIC --values a,b,... | --torque-limits a,b,...)
//   [--settle S] [--budget F] [--out DIR] [--threads N]
// Re-runs one tuning stage once per value: with the requirement's bound moved
// (a Pareto front, e.g. settling time against the overshoot bound), or with
// every scenario's per-wheel torque limit set (the smallest limit at which the
// stage's scenarios still settle by S seconds). Writes DIR/sweep.csv and a
// figure of the front. Its front_settle_all column is, for a requirement
// sweep, the fastest set of the whole sweep that meets the row's bound; for a
// torque-limit sweep (where a set is tuned for its own clamp), the row's own.
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "batch/processes.h"
#include "apps/search_strategy.h"
#include "io/atomic_file.h"
#include "report/gnuplot.h"
#include "base/input_error.h"
#include "base/interrupt.h"
#include "io/job_reader.h"
#include "io/gain_file.h"
#include "tuner/stage_variants.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

struct SweepOptions {
  std::string job, stage, requirement, out = "sweep_out";
  std::vector<double> values, torque_limits;
  double settle = 3.0;  // s, the settling bound the torque-limit search asks for
  double budget = 1.0;  // fraction of the stage's evaluations
  double torque_limit = 0;  // N m per wheel for a requirement sweep (0: none)
  std::string strategy;     // a strategy of `strategies` instead of the stage's own search
  std::string strategies = "bench/search.yaml";
  int threads = 0;
  bool quiet = false;
};

struct Point {
  double value = 0;   // the bound or the torque limit
  double cost = 0;
  double settle = 0, overshoot = 0, peak = 0;  // worst over the stage's scenarios
  double swept = 0;   // the swept requirement's metric, worst over them
  double front = 0;   // the best settling of any set of the sweep that meets this bound
  bool up = true;
  Gains gains;
};

const StageSpec& FindStage(const Job& job, const std::string& name) {
  if (!job.tuning) throw InputError(job.file + ": tuning: missing; nothing to sweep");
  for (const StageSpec& s : job.tuning->stages) {
    if (s.name == name) return s;
  }
  throw InputError(job.file + ": --stage: no tuning stage named '" + name + "'");
}

// The job with one value applied: the stage alone, its budget scaled.
Job Variant(const Job& base, const StageSpec& stage, const SweepOptions& o, double value, bool torque) {
  Job job = base;
  // Another strategy spends the stage's own budget its way.
  const StageSpec searched = o.strategy.empty() ? stage : Posed(stage, LoadStrategy(o.strategies, o.strategy), StageBudget(stage));
  StageSpec s = WithBudgetScaled(searched, o.budget);
  if (torque) {
    LimitTorque(&job, value);
    s = WithHardSettling(s, o.settle);
  } else {
    // The front: each point is the best the stage finds while honouring
    // this bound, under the --torque-limit clamp if one is given.
    if (o.torque_limit > 0) LimitTorque(&job, o.torque_limit);
    s = WithHardBound(s, o.requirement, value);
  }
  job.tuning->stages = {s};
  return job;
}

Point MeasurePoint(const Job& job, const TuneResult& r, double value, const std::string& swept) {
  Point p;
  p.value = value;
  p.cost = r.final_cost;
  p.gains = r.best;
  for (const std::string& name : job.tuning->stages[0].cost.scenarios) {
    const RunMetrics m = EvaluateScenario(job.plant, r.best, *job.FindScenario(name));
    p.up = p.up && !Failed(m.outcome);
    p.settle = std::max(p.settle, ReportedMetric(m, "settle_all"));
    p.overshoot = std::max(p.overshoot, m.overshoot_alpha);
    p.peak = std::max(p.peak, m.peak_torque);
    if (!swept.empty()) p.swept = std::max(p.swept, MetricByName(m, swept));
  }
  p.front = p.up ? p.settle : std::numeric_limits<double>::quiet_NaN();
  return p;
}

// A point as doubles after its index: what ranks send each other.
constexpr int kPointWidth = 8 + kNumGains;

void EncodePoint(const Point& p, std::vector<double>* out) {
  out->insert(out->end(), {p.value, p.cost, p.settle, p.overshoot, p.peak, p.swept, p.front, p.up ? 1.0 : 0.0});
  const std::array<double, kNumGains> g = p.gains.ToArray();
  out->insert(out->end(), g.begin(), g.end());
}

// The points of every rank ([index, point]...), in index order, up to the
// first one missing (a rank interrupted before it).
std::vector<Point> PointsInOrder(const std::vector<double>& rows) {
  std::map<int, Point> by_index;
  for (std::size_t at = 0; at + 1 + kPointWidth <= rows.size(); at += 1 + kPointWidth) {
    const double* x = rows.data() + at + 1;
    Point p;
    p.value = x[0], p.cost = x[1], p.settle = x[2], p.overshoot = x[3], p.peak = x[4], p.swept = x[5], p.front = x[6];
    p.up = x[7] != 0;
    std::array<double, kNumGains> g;
    std::copy(x + 8, x + 8 + kNumGains, g.begin());
    p.gains = Gains::FromArray(g);
    by_index[static_cast<int>(rows[at])] = p;
  }
  std::vector<Point> points;
  for (int i = 0; by_index.count(i); ++i) points.push_back(by_index[i]);
  return points;
}

void PrintPoint(const Point& p, bool torque, const std::string& requirement) {
  const std::string settle = std::isinf(p.settle) ? "never settles" : fmt::format("settle {:.3f} s", p.settle);
  std::cout << fmt::format("{} {:>8.4g}: {}, overshoot {:.3f} rad, peak torque {:.0f} N m{}\n",
                           torque ? "torque limit" : requirement, p.value, settle, p.overshoot, p.peak,
                           p.up ? "" : " (falls)");
}

// Each search is local and noisy, so a looser bound's own run may settle later
// than a set found for a tighter one. The front is what the sweep as a whole
// knows: for each bound, the fastest set of any of its runs that meets it.
void FillFront(std::vector<Point>* points) {
  for (Point& p : *points) {
    for (const Point& q : *points) {
      if (q.up && q.swept <= p.value && (std::isnan(p.front) || q.settle < p.front)) p.front = q.settle;
    }
  }
}

std::string SweepCsv(const std::vector<Point>& points, const std::string& what) {
  std::string s = what + ",cost,stays_up,settle_all,overshoot_alpha,peak_torque,front_settle_all,gains\n";
  for (const Point& p : points) {
    s += fmt::format("{},{},{},{},{},{},{},\"{}\"\n", p.value, p.cost, p.up ? 1 : 0, p.settle, p.overshoot, p.peak,
                     p.front, FormatGainsFlow(p.gains));
  }
  return s;
}

// What the sweep's figure says about its runs: the tilt they start from and
// where never-settled points are drawn (at the end of the longest run).
struct SweepFigure {
  double alpha0 = 0;  // rad
  double run_end = 0; // s
};

SweepFigure FigureOf(const Job& job, const StageSpec& stage) {
  SweepFigure f;
  for (const std::string& name : stage.cost.scenarios) {
    const Scenario& sc = *job.FindScenario(name);
    if (f.run_end == 0) f.alpha0 = sc.initial[kAlpha];
    f.run_end = std::max(f.run_end, sc.duration);
  }
  return f;
}

std::string SweepScript(bool torque, double settle, const SweepFigure& f) {
  // settle_all (column 4) is "inf" for a set that never settles: drawn apart,
  // at the end of the run, as an open red circle.
  const std::string settled = "(strcol(4) eq 'inf' ? 1/0 : $4)";
  const std::string never = fmt::format("(strcol(4) eq 'inf' ? {} : 1/0)", f.run_end);
  const std::string never_title = fmt::format("never settles (drawn at the end of the run, {} s)", f.run_end);
  std::string s = GnuplotPreamble() + "set output twbmr_figures.'sweep.png'\n";
  if (torque) {
    s += fmt::format("set logscale x\nset xlabel 'per-wheel torque limit (N m)'\nset ylabel 'settling time (s)'\n"
                     "set title 'Re-tuned at each torque limit: settling from alpha(0) = {} rad'\n"
                     "plot 'sweep.csv' using 1:{} with linespoints lw 2 pt 7 title 'settle_all', "
                     "'' using 1:{} with points pt 6 ps 2 lc rgb 'red' title '{}', {} with lines dt 2 title 'target'\n",
                     f.alpha0, settled, never, never_title, settle);
  } else {
    // Neighbouring bounds land close together: labels alternate above and below.
    const std::string y = fmt::format("(strcol(4) eq 'inf' ? {} : $4)", f.run_end);
    s += fmt::format("set xlabel 'alpha overshoot (rad)'\nset ylabel 'settling time (s)'\nset offsets 0, 0.1, 0.5, 0.5\n"
                     "set title 'Trade-off found by re-tuning with each overshoot bound, from alpha(0) = {} rad'\n"
                     "plot 'sweep.csv' using 5:{} with points pt 7 ps 1.5 title 'the set tuned for each bound (labelled)', "
                     "'' using 5:{} with points pt 6 ps 2 lc rgb 'red' title '{}', "
                     "'' using 5:{}:(int($0) % 2 ? '' : sprintf('%.2f', $1)) with labels offset 1,1 notitle, "
                     "'' using 5:{}:(int($0) % 2 ? sprintf('%.2f', $1) : '') with labels offset 1,-1 notitle, "
                     "'' using 1:7 with steps lw 2 title 'front: fastest set of the sweep within the bound'\n",
                     f.alpha0, settled, never, never_title, y, y);
  }
  return s;
}

int RunSweep(const SweepOptions& o) {
  const bool torque = !o.torque_limits.empty();
  if (torque == !o.values.empty()) throw InputError("sweep: give either --requirement with --values, or --torque-limits");
  if (!torque && o.requirement.empty()) throw InputError("sweep: --values needs --requirement METRIC");
  if (torque && o.torque_limit > 0) throw InputError("sweep: --torque-limit goes with --requirement; --torque-limits sweeps the limit");
  if (!torque && !IsMetricName(o.requirement)) throw InputError("sweep: --requirement: unknown metric '" + o.requirement + "'");
  const Job base = LoadJob(o.job);
  if (!base.gains) throw InputError(o.job + ": gains: missing; the sweep starts from the job's gains");
  const StageSpec& stage = FindStage(base, o.stage);
  if (!o.strategy.empty()) LoadStrategy(o.strategies, o.strategy);  // before any output
  MakeDirectories(o.out, "output");
  InstallInterruptHandlers();
  const std::vector<double>& values = torque ? o.torque_limits : o.values;
  // In an MPI job each rank tunes every N-th point with its own threads, and
  // the points come back to every rank in order.
  const int ranks = ProcessCount();
  std::vector<double> mine;
  for (std::size_t i = static_cast<std::size_t>(ProcessRank()); i < values.size(); i += static_cast<std::size_t>(ranks)) {
    const Job job = Variant(base, stage, o, values[i], torque);
    TuneOptions t;
    t.threads = o.threads;
    t.seed = base.tuning->seed;
    t.progress = !o.quiet && ranks == 1;
    t.in_this_process = true;
    const TuneResult r = Tune(job, *job.tuning, t);
    if (r.interrupted) break;  // keep the points done so far
    const Point p = MeasurePoint(job, r, values[i], torque ? "" : o.requirement);
    mine.push_back(static_cast<double>(i));
    EncodePoint(p, &mine);
    if (ranks == 1) PrintPoint(p, torque, o.requirement);
  }
  std::vector<Point> points = PointsInOrder(AllGatherDoubles(mine));
  const bool stopped = AgreeStop();
  if (!IsRootProcess()) return stopped ? InterruptExitStatus() : 0;  // rank 0 alone writes
  if (ranks > 1) {
    for (const Point& p : points) PrintPoint(p, torque, o.requirement);
  }
  if (!torque) {
    FillFront(&points);
    for (const Point& p : points) {
      if (p.front < p.settle) {
        std::cout << fmt::format("front at {} {:.4g}: {:.3f} s, by a set of the sweep tuned for a tighter bound\n",
                                 o.requirement, p.value, p.front);
      }
    }
  }
  WriteFileAtomically(o.out + "/sweep.csv", SweepCsv(points, torque ? "torque_limit" : o.requirement + "_max"));
  RunGnuplot(o.out, SweepScript(torque, o.settle, FigureOf(base, stage)));
  if (torque) {
    const Point* best = nullptr;
    for (const Point& p : points) {
      if (p.up && p.settle <= o.settle && (!best || p.value < best->value)) best = &p;
    }
    if (best) {
      std::cout << fmt::format("smallest torque limit that settles by {} s: {} N m per wheel\n", o.settle, best->value);
    } else {
      std::cout << fmt::format("no torque limit of the sweep settles by {} s\n", o.settle);
    }
  }
  return stopped ? InterruptExitStatus() : 0;
}

}  // namespace

std::function<int()> AddSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Re-tune one stage per value: a Pareto front or a torque-limit search");
  sub->add_option("JOB", o->job, "Job file (YAML) with a tuning: section")->required();
  sub->add_option("--stage", o->stage, "Tuning stage to re-run")->required();
  sub->add_option("--requirement", o->requirement, "Metric whose requirement bound is swept (e.g. overshoot_alpha)");
  sub->add_option("--values", o->values, "Bounds to sweep, comma separated")->delimiter(',');
  sub->add_option("--torque-limits", o->torque_limits, "Per-wheel torque limits to sweep (N m), comma separated")
      ->delimiter(',')->check(CLI::PositiveNumber);
  sub->add_option("--torque-limit", o->torque_limit,
                  "Per-wheel torque limit (N m) of every scenario in a requirement sweep: a front a motor can drive")
      ->check(CLI::PositiveNumber);
  sub->add_option("--strategy", o->strategy,
                  "Search each point with this strategy of --strategies (at the stage's budget) instead of the stage's own");
  sub->add_option("--strategies", o->strategies, "Strategies file (twbmr bench --search's)")->capture_default_str();
  sub->add_option("--settle", o->settle, "Settling bound of the torque-limit search (s)")->capture_default_str();
  sub->add_option("--budget", o->budget, "Fraction of the stage's evaluations per value")
      ->capture_default_str()->check(CLI::Range(0.01, 10.0));
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  AddThreadsOption(sub, &o->threads, "Threads (0: all cores)");
  sub->add_flag("--quiet", o->quiet, "No progress lines");
  return [o] { return RunSweep(*o); };
}

}  // namespace twbmr
