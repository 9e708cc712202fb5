// twbmr poles JOB [--scenario NAME] [--max-overshoot RAD] [--step S] [--max-rate R] [--k1 K] [--k2 K]
// The linear design of the balancing loop (core/sliding_linearisation.h):
// place the three poles of its sliding-manifold linearisation on a grid (one
// real pole and a complex pair), simulate each design from the scenario, and
// print the one that settles first with the overshoot bound met. It bounds
// what kx, gamma/zeta and c3 alone can do; the tuner adds the terminal terms.
#include <omp.h>

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "apps/command.h"
#include "apps/job_gains.h"
#include "core/sliding_linearisation.h"
#include "objectives/metrics.h"
#include "tuner/job_reader.h"
#include "tuner/result_files.h"

namespace twbmr {
namespace {

struct PolesOptions {
  std::string job, gains, scenario = "balance";
  double max_overshoot = 0.4;  // rad
  double step = 0.25;          // 1/s between grid points
  double max_rate = 8;         // 1/s, the fastest pole tried
  double k1 = 1, k2 = 500;     // a fast reaching law: the linearisation assumes S stays at 0
};

struct Design {
  double real = 0, sigma = 0, omega = 0;  // poles -real and -sigma +- j omega
  double settle = 1e9, overshoot = 0, peak = 0;
  Gains gains;
};

Design Simulated(const Job& job, Gains base, const Scenario& sc, double r, double sg, double w) {
  Design d;
  d.real = r;
  d.sigma = sg;
  d.omega = w;
  const double q = sg * sg + w * w;
  Gains g = base;
  g.c1 = g.c2 = g.c4 = 0;  // the linear design
  d.gains = PlaceBalancingPoles(job.plant, g, {r + 2 * sg, 2 * sg * r + q, r * q});
  if (!(d.gains.c3 > 0 && d.gains.kx > 0 && d.gains.gamma > 0)) return d;
  const RunMetrics m = EvaluateScenario(job.plant, d.gains, sc);
  if (m.failed()) return d;
  d.settle = std::max({m.signal[kSigEx].settle, m.signal[kSigV].settle, m.signal[kSigAlpha].settle});
  d.overshoot = m.overshoot_alpha;
  d.peak = m.peak_torque;
  return d;
}

int RunPoles(const PolesOptions& o) {
  const Job job = LoadJob(o.job);
  Gains base = ResolveGains(job, o.gains);
  base.k1 = o.k1;
  base.k2 = o.k2;
  const Scenario& sc = SelectScenario(job, o.scenario);
  std::vector<double> grid;
  for (double v = o.step; v <= o.max_rate + 1e-9; v += o.step) grid.push_back(v);
  const int n = static_cast<int>(grid.size());
  const int total = n * n * (n + 1);  // omega also takes 0
  std::vector<Design> designs(static_cast<std::size_t>(total));
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < total; ++i) {
    const int a = i / (n * (n + 1)), b = (i / (n + 1)) % n, c = i % (n + 1);
    designs[i] = Simulated(job, base, sc, grid[a], grid[b], c == 0 ? 0.0 : grid[c - 1]);
  }
  // Reduced in grid order: the answer does not depend on the threads.
  const Design* best = nullptr;
  for (const Design& d : designs) {
    if (d.overshoot <= o.max_overshoot && d.settle < 1e9 && (!best || d.settle < best->settle)) best = &d;
  }
  std::cout << fmt::format("{} designs simulated on {}\n", total, sc.name);
  if (!best) {
    std::cout << fmt::format("no design of the grid keeps the overshoot within {} rad\n", o.max_overshoot);
    return 0;
  }
  std::cout << fmt::format("fastest with overshoot <= {} rad: poles -{} and -{} +- {}j; settles in {:.3f} s, "
                           "overshoot {:.3f} rad, peak torque {:.0f} N m\n",
                           o.max_overshoot, best->real, best->sigma, best->omega, best->settle, best->overshoot, best->peak);
  std::cout << "gains: " << FormatGainsMap(best->gains) << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddPolesCommand(CLI::App& app) {
  auto o = std::make_shared<PolesOptions>();
  CLI::App* sub = app.add_subcommand("poles", "Best linear pole placement of the balancing loop under an overshoot bound");
  sub->add_option("JOB", o->job, "Job file (YAML)")->required();
  sub->add_option("--gains", o->gains, "Gain set for the gains the design leaves alone; default: the job's");
  sub->add_option("--scenario", o->scenario, "Scenario to simulate")->capture_default_str();
  sub->add_option("--max-overshoot", o->max_overshoot, "Overshoot bound (rad)")->capture_default_str();
  sub->add_option("--step", o->step, "Grid step of the pole rates (1/s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--k1", o->k1, "Switching gain of the designs")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--k2", o->k2, "Reaching gain of the designs (1/s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--max-rate", o->max_rate, "Fastest pole rate tried (1/s)")->capture_default_str()->check(CLI::PositiveNumber);
  return [o] { return RunPoles(*o); };
}

}  // namespace twbmr
