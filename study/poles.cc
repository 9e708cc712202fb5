#include "study/poles.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "core/lanes.h"

#include "base/progress.h"
#include "batch/batch_evaluator.h"
#include "io/job_selection.h"
#include "core/sliding_linearisation.h"
#include "objectives/metrics.h"
#include "io/atomic_file.h"
#include "report/gnuplot.h"
#include "base/input_error.h"
#include "io/job_reader.h"
#include "io/gain_file.h"

namespace twbmr {
namespace {

struct Design {
  double real = 0, sigma = 0, omega = 0;  // poles -real and -sigma +- j omega
  double settle = 1e9, overshoot = 0, peak = 0;
  bool up = false;
  Gains gains;
};

// The scenario started from `scale` times its initial state, with the bands
// scaled alike: for the linearisation the response is then the same curve.
// The reference and any disturbance stay as they are (the balance case holds
// the origin undisturbed).
struct ScaledCase {
  Scenario scenario;
  Bands bands;
  double scale = 1;
};

ScaledCase Scaled(const Scenario& sc, double scale) {
  ScaledCase c{sc, {}, scale};
  c.scenario.initial = sc.initial * scale;
  c.bands.position *= scale;
  c.bands.speed *= scale;
  c.bands.angle *= scale;
  return c;
}

Gains Placed(const Job& job, Gains g, double r, double sg, double w) {
  const double q = sg * sg + w * w;
  g.c1 = g.c2 = g.c4 = 0;  // the linear design
  return PlaceBalancingPoles(job.plant, g, {r + 2 * sg, 2 * sg * r + q, r * q});
}

// The gains a design runs with on the case. The switching gain k1 scales
// too: it is a torque, and unscaled it would chatter across bands scaled far
// below it.
Gains RunGains(const Design& d, const ScaledCase& c) {
  Gains g = d.gains;
  g.k1 *= c.scale;
  return g;
}

// Settling and overshoot (relative to the scale) of the design from its run.
void Measured(const RunMetrics& m, const ScaledCase& c, Design* d) {
  d->up = !Failed(m.outcome);
  if (!d->up) return;
  d->settle = BalanceSettle(m);
  d->overshoot = m.overshoot_alpha / c.scale;
  d->peak = m.peak_torque;
}

// The designs on the case, the machine's lanes at a time (core/lanes.h).
void MeasureDesigns(const Job& job, const ScaledCase& c, const std::vector<Design*>& designs) {
  std::vector<Gains> gains;
  for (const Design* d : designs) gains.push_back(RunGains(*d, c));
  std::vector<LaneRun> runs;
  for (const Gains& g : gains) runs.push_back({&c.scenario, &g});
  const std::vector<RunMetrics> metrics = EvaluateInLanes(job.plant, runs, c.bands);
  for (std::size_t i = 0; i < designs.size(); ++i) Measured(metrics[i], c, designs[i]);
}

// A design of the grid, not yet measured; gains_valid when it can run.
Design PlacedDesign(const Job& job, const Gains& base, double r, double sg, double w, bool* gains_valid) {
  Design d;
  d.real = r;
  d.sigma = sg;
  d.omega = w;
  d.gains = Placed(job, base, r, sg, w);
  *gains_valid = d.gains.c3 > 0 && d.gains.kx > 0 && d.gains.gamma > 0;
  return d;
}

// The most designs a scan may ask for (docs/guarantees.md, "Limits and stops"): n rates give
// n^2 (n + 1) designs, each a simulated run.
constexpr double kMaxPoleDesigns = 200000;

// Refuses a grid beyond the limit before anything is simulated.
void CheckGrid(const PolesSpec& o) {
  const double n = std::floor((o.max_rate + 1e-9) / o.step);
  const double designs = n * n * (n + 1);
  if (!(designs <= kMaxPoleDesigns)) {
    throw InputError(fmt::format("--step: {} /s up to --max-rate {} /s is {:.4g} designs; a scan may simulate at most {:.0f} "
                                 "(a coarser --step or a lower --max-rate)",
                                 o.step, o.max_rate, designs, kMaxPoleDesigns));
  }
}

// The grid's fastest design with the overshoot bound met; not up if none is.
Design FastestDesign(const Job& job, const Gains& base, const ScaledCase& c, const PolesSpec& o, int* simulated) {
  std::vector<double> grid;
  for (double v = o.step; v <= o.max_rate + 1e-9; v += o.step) grid.push_back(v);
  const int n = static_cast<int>(grid.size());
  const int total = n * n * (n + 1);  // omega also takes 0
  std::vector<Design> designs(static_cast<std::size_t>(total));
  ProgressLine progress(!o.quiet, fmt::format("poles from {:.3g} x the tilt", c.scale), "designs", total);
  const int lanes = Lanes();
  MakeEvaluator(0)->Map((total + lanes - 1) / lanes, 0, [&](int t, double*) {
    std::vector<Design*> valid;
    for (int i = t * lanes; i < std::min(total, (t + 1) * lanes); ++i) {
      const int a = i / (n * (n + 1)), b = (i / (n + 1)) % n, k = i % (n + 1);
      bool gains_valid = false;
      Design& d = designs[static_cast<std::size_t>(i)];
      d = PlacedDesign(job, base, grid[a], grid[b], k == 0 ? 0.0 : grid[k - 1], &gains_valid);
      if (gains_valid) valid.push_back(&d);
      progress.Count();
    }
    MeasureDesigns(job, c, valid);
  });
  progress.Finish();
  // Reduced in grid order: the answer does not depend on the threads.
  Design best;
  for (const Design& d : designs) {
    if (d.up && d.overshoot <= o.max_overshoot && d.settle < best.settle) best = d;
  }
  *simulated = total;
  return best;
}

// unit: how the overshoot reads ("rad", or "x the tilt" when scaled).
std::string Describe(const Design& d, const char* unit) {
  return fmt::format("poles -{} and -{} +- {}j; settles in {:.3f} s, overshoot {:.3f} {}, peak torque {:.0f} N m",
                     d.real, d.sigma, d.omega, d.settle, d.overshoot, unit, d.peak);
}

int RunSingle(const Job& job, const Gains& base, const Scenario& sc, const PolesSpec& o) {
  int total = 0;
  const Design best = FastestDesign(job, base, Scaled(sc, 1), o, &total);
  std::cout << fmt::format("{} designs simulated on {}\n", total, sc.name);
  if (!best.up) {
    std::cout << fmt::format("no design of the grid keeps the overshoot within {} rad\n", o.max_overshoot);
    return 0;
  }
  std::cout << fmt::format("fastest with overshoot <= {} rad: {}\n", o.max_overshoot, Describe(best, "rad"));
  std::cout << "gains: " << FormatGainsFlow(best.gains) << "\n";
  return 0;
}

// One row per tilt: the fastest design from that tilt, and the design that is
// fastest from the smallest tilt (the linear optimum) simulated from it.
struct TiltRow {
  double tilt = 0;
  Design fastest, linear_optimum;
};

// A result of the design, or NaN (written "nan") where it has none.
double ValueIfUp(const Design& d, double value) { return d.up ? value : std::numeric_limits<double>::quiet_NaN(); }

std::string TiltCsv(const std::vector<TiltRow>& rows, const PlantParams& p) {
  std::string s = "tilt,fastest_settle,fastest_overshoot_ratio,fastest_peak_torque,fastest_rho,"
                  "singular_rho,linear_optimum_up,linear_optimum_settle,linear_optimum_overshoot_ratio,fastest_gains\n";
  for (const TiltRow& r : rows) {
    const Design& f = r.fastest;
    const Design& l = r.linear_optimum;
    s += fmt::format("{},{},{},{},{},{},{},{},{},\"{}\"\n", r.tilt, ValueIfUp(f, f.settle), ValueIfUp(f, f.overshoot), ValueIfUp(f, f.peak),
                     ValueIfUp(f, f.gains.gamma / f.gains.zeta), SingularRho(p, r.tilt), l.up ? 1 : 0, ValueIfUp(l, l.settle),
                     ValueIfUp(l, l.overshoot), f.up ? FormatGainsFlow(f.gains) : "");
  }
  return s;
}

std::string TiltScript(double max_overshoot, double step) {
  return GnuplotPreamble() + fmt::format(
      "set output twbmr_figures.'tilt.png'\nset multiplot layout 2,1 title 'Linear designs of the balancing loop (twbmr poles, grid step {} /s)'\n"
      "set xlabel 'initial tilt alpha(0) (rad)'\nset yrange [0:*]\n"
      "set ylabel 'settling time (s)'\nset title 'Fastest design with overshoot <= {} x the tilt (bands scaled with the tilt)'\n"
      "plot 'tilt.csv' using 1:2 with linespoints lw 2 pt 7 title 'fastest design from this tilt', "
      "3 with lines dt 2 title 'paper: about 3 s'\n"
      "set ylabel 'overshoot / tilt'\nset title 'The small-tilt optimum started from larger tilts (missing where it falls)'\n"
      "plot 'tilt.csv' using 1:9 with linespoints lw 2 pt 5 title 'small-tilt optimum', "
      "{} with lines dt 2 title 'bound'\nunset multiplot\n",
      step, max_overshoot, max_overshoot);
}

int RunTilts(const Job& job, const Gains& base, const Scenario& sc, const PolesSpec& o) {
  const double alpha0 = sc.initial[kAlpha];
  if (alpha0 == 0) {
    throw InputError(o.job + ": scenarios: '" + sc.name + "' starts upright (alpha 0); --tilts needs a tilted start to scale");
  }
  std::vector<double> tilts = o.tilts;
  std::sort(tilts.begin(), tilts.end());
  if (!o.out.empty()) MakeDirectories(o.out, "output");
  std::vector<TiltRow> rows;
  for (double tilt : tilts) {
    const ScaledCase c = Scaled(sc, tilt / alpha0);
    TiltRow row;
    row.tilt = tilt;
    int total = 0;
    row.fastest = FastestDesign(job, base, c, o, &total);
    if (rows.empty()) {
      row.linear_optimum = row.fastest;
    } else {
      row.linear_optimum.gains = rows.front().fastest.gains;
      MeasureDesigns(job, c, {&row.linear_optimum});
    }
    rows.push_back(row);
    const Design& f = row.fastest;
    std::cout << fmt::format("tilt {:.3g} rad: {}; small-tilt optimum: {}\n", tilt,
                             f.up ? Describe(f, "x the tilt") : "no design within the bound",
                             row.linear_optimum.up ? fmt::format("{:.3f} s, overshoot {:.3f} x the tilt",
                                                                 row.linear_optimum.settle, row.linear_optimum.overshoot)
                                                   : "falls");
  }
  if (!o.out.empty()) {
    WriteFileAtomically(o.out + "/tilt.csv", TiltCsv(rows, job.plant));
    RunGnuplot(o.out, TiltScript(o.max_overshoot, o.step));
  }
  return 0;
}

}  // namespace

int RunPoles(const PolesSpec& o) {
  CheckGrid(o);
  Job job = LoadJob(o.job);
  Gains base = ResolveGains(&job, o.gains);
  base.k1 = o.k1;
  base.k2 = o.k2;
  const Scenario& sc = SelectScenario(job, o.scenario);
  return o.tilts.empty() ? RunSingle(job, base, sc, o) : RunTilts(job, base, sc, o);
}

}  // namespace twbmr
