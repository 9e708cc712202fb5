// The linear design of the balancing loop (core/sliding_linearisation.h):
// place the three poles of its sliding-manifold linearisation on a grid (one
// real pole and a complex pair), simulate each design from the scenario, and
// print the one that settles first with the overshoot bound met. It bounds
// what kx, gamma/zeta and c3 alone can do; the tuner adds the terminal terms.
// With --tilts it reruns the grid from smaller initial tilts, bands and bound
// scaled alike, so that the smallest tilt shows the linear model's own limit
// and the larger ones how the nonlinearity of a 1 rad start costs settling.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct PolesSpec {
  std::string job, gains, scenario = "balance", out;
  double max_overshoot = 0.4;  // rad, from the scenario's own tilt
  double step = 0.25;          // 1/s between grid points
  double max_rate = 8;         // 1/s, the fastest pole tried
  double k1 = 1, k2 = 500;     // a fast reaching law: the linearisation assumes S stays at 0
  std::vector<double> tilts;   // rad: rerun the grid from each initial tilt
  bool quiet = false;
};

// Runs the scan, prints the best design (per tilt) and writes the tilt
// files; returns the exit status.
int RunPoles(const PolesSpec& spec);

}  // namespace twbmr
