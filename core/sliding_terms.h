// The terminal terms of the fast terminal sliding surfaces (eq. 45) and the
// finite convergence time they give on the surface (eqs. 50-51).
#pragma once

#include <algorithm>
#include <cmath>

namespace twbmr {

inline double Sign(double e) { return e > 0 ? 1.0 : (e < 0 ? -1.0 : 0.0); }

// sig(e, r) = sign(e) |e|^r.
inline double Sig(double e, double r) { return Sign(e) * std::pow(std::abs(e), r); }

// d sig(e, r)/de = r |e|^(r-1), with |e| floored at eps: it is unbounded at 0.
inline double DPow(double e, double r, double eps) { return r * std::pow(std::max(std::abs(e), eps), r - 1.0); }

// Time for e_dot = -c1 e - c2 sig(e, q/p) to bring e from e0 to exactly 0
// (eq. 50): p / (c1 (p - q)) ln((c1 |e0|^((p-q)/p) + c2) / c2).
inline double TerminalConvergenceTime(double c1, double c2, int q, int p, double e0) {
  const double r = static_cast<double>(p - q) / p;
  return p / (c1 * (p - q)) * std::log((c1 * std::pow(std::abs(e0), r) + c2) / c2);
}

}  // namespace twbmr
