#include "core/sliding_terms.h"

#include <cmath>

#include <gtest/gtest.h>

namespace twbmr {
namespace {

// sig(e, r) = sign(e) |e|^r (docs/model.md §3).
double Sig(double e, double r) { return (e > 0 ? 1.0 : (e < 0 ? -1.0 : 0.0)) * std::pow(std::abs(e), r); }

// On the first-layer surface S_x = 0, e_dot = -c1 e - c2 sig(e, q1/p1): e
// reaches 0 in the finite time of eq. (50). Integrated with RK4 down to a tiny
// e_end (the last stretch to exactly 0 is stiff); the ODE is time-invariant,
// so the time from e_end to 0 is the formula's T(e_end).
double TimeToReach(double c1, double c2, int q, int p, double e0, double e_end, double t_max) {
  const double r = static_cast<double>(q) / p;
  const auto f = [&](double e) { return -c1 * e - c2 * Sig(e, r); };
  const double h = 1e-5;
  double e = e0, t = 0;
  while (e > e_end && t < t_max) {
    const double k1 = f(e), k2 = f(e + 0.5 * h * k1), k3 = f(e + 0.5 * h * k2), k4 = f(e + h * k3);
    const double next = e + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (next <= e_end) return t + h * (e - e_end) / (e - next);  // crossing inside the step
    e = next;
    t += h;
  }
  return t;
}

TEST(SlidingTerms, FirstLayerSurfaceReachesZeroInTheTimeOfEq50) {
  struct Case { double c1, c2; int q, p; double e0; };
  for (const Case& c : {Case{0.5, 0.1, 5, 7, 1.0}, Case{2.0, 0.3, 5, 7, 0.4}, Case{1.0, 1.0, 3, 5, 2.0}}) {
    const double analytic = TerminalConvergenceTime(c.c1, c.c2, c.q, c.p, c.e0);
    const double e_end = 1e-10 * c.e0;
    const double tail = TerminalConvergenceTime(c.c1, c.c2, c.q, c.p, e_end);
    ASSERT_LT(tail, 0.005 * analytic);  // the formula's tail is a small part
    const double simulated = TimeToReach(c.c1, c.c2, c.q, c.p, c.e0, e_end, 100) + tail;
    EXPECT_NEAR(simulated, analytic, 0.01 * analytic) << "c1 " << c.c1 << " c2 " << c.c2;
  }
}

TEST(SlidingTerms, LinearSurfaceAloneNeverReachesZero) {
  // Without the terminal term the decay is only exponential: the finite time
  // is the terminal term's doing.
  EXPECT_GE(TimeToReach(0.5, 0.0, 5, 7, 1.0, 1e-10, 30), 30.0);
}

}  // namespace
}  // namespace twbmr
