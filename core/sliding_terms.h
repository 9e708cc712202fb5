// The finite convergence time the terminal terms of the fast terminal
// sliding surfaces (eq. 45) give on the surface (eqs. 50-51). The terms
// themselves are in the lanes' controller (core/lane_vector-inl.h).
#pragma once

#include <algorithm>
#include <cmath>

namespace twbmr {

// Time for e_dot = -c1 e - c2 sig(e, q/p) to bring e from e0 to exactly 0
// (eq. 50): p / (c1 (p - q)) ln((c1 |e0|^((p-q)/p) + c2) / c2).
inline double TerminalConvergenceTime(double c1, double c2, int q, int p, double e0) {
  const double r = static_cast<double>(p - q) / p;
  return p / (c1 * (p - q)) * std::log((c1 * std::pow(std::abs(e0), r) + c2) / c2);
}

}  // namespace twbmr
