#include "study/sweep.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/interrupt.h"
#include "batch/processes.h"
#include "batch/striped_tasks.h"
#include "io/atomic_file.h"
#include "io/gain_file.h"
#include "io/job_reader.h"
#include "io/job_selection.h"
#include "objectives/metrics.h"
#include "report/gnuplot.h"
#include "study/search_strategy.h"
#include "tuner/stage_outcome.h"
#include "tuner/stage_variants.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

// The strategy the points are searched with, or nullopt for the stage's own.
std::optional<Strategy> SweepStrategy(const SweepSpec& o) {
  if (o.strategy == "stage") return std::nullopt;
  if (!o.strategy.empty()) return LoadStrategy(o.strategies, o.strategy);
  const std::string fallback = SweepDefaultStrategy(o.strategies, o.job, o.stage);
  if (fallback.empty()) return std::nullopt;
  return LoadStrategy(o.strategies, fallback);
}

// The job with one value applied: the stage alone, its budget scaled.
Job Variant(const Job& base, const StageSpec& stage, const std::optional<Strategy>& strategy, const SweepSpec& o,
            double value, bool torque) {
  Job job = base;
  // Another strategy spends the stage's own budget its way.
  const StageSpec searched = strategy ? Posed(stage, *strategy, StageBudget(stage)) : stage;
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

SweepPoint MeasurePoint(const Job& job, const TuneResult& r, double value, const std::string& swept) {
  const StageOutcome m = MeasureOnStage(job, job.tuning->stages[0].cost, r.best_set, swept);
  SweepPoint p;
  p.value = value;
  p.cost = r.final_cost;
  p.gains = r.best;
  p.up = m.up;
  p.settle = m.settle;
  p.overshoot = m.overshoot;
  p.peak = m.peak;
  p.swept = m.swept;
  p.front = p.up ? p.settle : std::numeric_limits<double>::quiet_NaN();
  return p;
}

void PrintPoint(const SweepPoint& p, bool torque, const std::string& requirement) {
  const std::string settle = std::isinf(p.settle) ? "never settles" : fmt::format("settle {:.3f} s", p.settle);
  std::cout << fmt::format("{} {:>8.4g}: {}, overshoot {:.3f} rad, peak torque {:.0f} N m{}\n",
                           torque ? "torque limit" : requirement, p.value, settle, p.overshoot, p.peak,
                           p.up ? "" : " (falls)");
}

// Meets its own bound: stays up and the swept metric within it.
bool Feasible(const SweepPoint& p) { return p.up && p.swept <= p.value; }

// The front, tightest bound first: each point's search starts from the set
// of the point before it (which meets this looser bound too), and a point
// keeps that set where its own search found none that settles sooner. No
// point is worse than one found before, and a looser bound never settles
// later than a tighter one. Every tuning spans all ranks. False when
// interrupted, with the points done so far in *points.
bool TuneFront(const Job& base, const StageSpec& stage, const std::optional<Strategy>& strategy, const SweepSpec& o,
               std::vector<SweepPoint>* points) {
  std::vector<int> order(o.values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return o.values[a] < o.values[b]; });
  std::vector<std::optional<SweepPoint>> done(o.values.size());
  const SweepPoint* tighter = nullptr;
  for (const int i : order) {
    Job job = Variant(base, stage, strategy, o, o.values[i], false);
    if (tighter && Feasible(*tighter)) job.gains = tighter->gains;
    TuneOptions t;
    t.threads = o.threads;
    t.seed = base.tuning->seed;
    t.progress = !o.quiet && ProcessCount() == 1;
    const TuneResult r = Tune(job, *job.tuning, t);
    if (r.interrupted) break;  // keep the points done so far
    SweepPoint p = MeasurePoint(job, r, o.values[i], o.requirement);
    if (tighter && Feasible(*tighter) && (!Feasible(p) || tighter->settle < p.settle)) {
      const double value = p.value;
      p = *tighter;
      p.value = value;
    }
    if (IsRootProcess()) PrintPoint(p, false, o.requirement);
    done[i] = p;
    tighter = &*done[i];
  }
  for (const std::optional<SweepPoint>& p : done) {
    if (p) points->push_back(*p);
  }
  return points->size() == o.values.size();
}

// A point as the doubles it travels between ranks as.
std::vector<double> EncodePoint(const SweepPoint& p) {
  std::vector<double> row = {p.value, p.cost, p.settle, p.overshoot, p.peak, p.swept, p.front, p.up ? 1.0 : 0.0};
  const std::array<double, kNumGains> g = p.gains.ToArray();
  row.insert(row.end(), g.begin(), g.end());
  return row;
}

SweepPoint DecodePoint(const std::vector<double>& x) {
  SweepPoint p;
  p.value = x[0], p.cost = x[1], p.settle = x[2], p.overshoot = x[3], p.peak = x[4], p.swept = x[5], p.front = x[6];
  p.up = x[7] != 0;
  std::array<double, kNumGains> g;
  std::copy(x.begin() + 8, x.begin() + 8 + kNumGains, g.begin());
  p.gains = Gains::FromArray(g);
  return p;
}

std::string SweepCsv(const std::vector<SweepPoint>& points, const std::string& what) {
  std::string s = what + ",cost,stays_up,settle_all,overshoot_alpha,peak_torque,front_settle_all,gains\n";
  for (const SweepPoint& p : points) {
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

}  // namespace

void FillFront(std::vector<SweepPoint>* points) {
  for (SweepPoint& p : *points) {
    p.front = std::numeric_limits<double>::quiet_NaN();
    for (const SweepPoint& q : *points) {
      if (q.up && q.swept <= p.value && (std::isnan(p.front) || q.settle < p.front)) p.front = q.settle;
    }
  }
}


int RunSweep(const SweepSpec& o) {
  const bool torque = !o.torque_limits.empty();
  if (torque == !o.values.empty()) throw InputError("sweep: give either --requirement with --values, or --torque-limits");
  if (!torque && o.requirement.empty()) throw InputError("sweep: --values needs --requirement METRIC");
  if (torque && o.torque_limit > 0) throw InputError("sweep: --torque-limit goes with --requirement; --torque-limits sweeps the limit");
  if (!torque && !IsMetricName(o.requirement)) throw InputError("sweep: --requirement: unknown metric '" + o.requirement + "'");
  const Job base = LoadJob(o.job, "", o.identified);
  if (!base.gains) throw InputError(o.job + ": gains: missing; the sweep starts from the job's gains");
  const StageSpec& stage = SelectStage(base, o.stage);
  const std::optional<Strategy> strategy = SweepStrategy(o);  // before any output
  if (!o.quiet) {
    std::cout << fmt::format("searching each point with {}\n",
                             strategy ? "the strategy " + strategy->name + " of " + o.strategies : "the stage's own search");
  }
  MakeDirectories(o.out, "output");
  InstallInterruptHandlers();
  std::vector<SweepPoint> points;
  if (torque) {
    // In an MPI job each rank tunes every N-th limit with its own threads,
    // and the points come back to every rank in order.
    const int ranks = ProcessCount();
    const auto tune_point = [&](int i) -> std::optional<std::vector<double>> {
      const Job job = Variant(base, stage, strategy, o, o.torque_limits[i], true);
      TuneOptions t;
      t.threads = o.threads;
      t.seed = base.tuning->seed;
      t.progress = !o.quiet && ranks == 1;
      t.in_this_process = true;
      const TuneResult r = Tune(job, *job.tuning, t);
      if (r.interrupted) return std::nullopt;  // keep the points done so far
      const SweepPoint p = MeasurePoint(job, r, o.torque_limits[i], "");
      if (ranks == 1) PrintPoint(p, true, o.requirement);
      return EncodePoint(p);
    };
    for (const std::vector<double>& row : StripedOverProcesses(static_cast<int>(o.torque_limits.size()), tune_point)) {
      points.push_back(DecodePoint(row));
    }
    if (ranks > 1 && IsRootProcess()) {
      for (const SweepPoint& p : points) PrintPoint(p, true, o.requirement);
    }
  } else {
    TuneFront(base, stage, strategy, o, &points);
  }
  const bool stopped = AgreeStop();
  if (!IsRootProcess()) return stopped ? InterruptExitStatus() : 0;  // rank 0 alone writes
  if (!torque) {
    FillFront(&points);
    for (const SweepPoint& p : points) {
      if (p.front < p.settle) {
        std::cout << fmt::format("front at {} {:.4g}: {:.3f} s, by a set of the sweep tuned for a tighter bound\n",
                                 o.requirement, p.value, p.front);
      }
    }
  }
  WriteFileAtomically(o.out + "/sweep.csv", SweepCsv(points, torque ? "torque_limit" : o.requirement + "_max"));
  RunGnuplot(o.out, SweepScript(torque, o.settle, FigureOf(base, stage)));
  if (torque) {
    const SweepPoint* best = nullptr;
    for (const SweepPoint& p : points) {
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

}  // namespace twbmr
