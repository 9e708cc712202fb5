#include "objectives/wheel_torques.h"

#include <cmath>

#include "core/actuator.h"

namespace twbmr {
namespace {

// One sample period of the lag for one torque: w and dw/dtau advance to the
// period's end, and the period's average of w(t) with its derivative.
struct LagStep {
  double w, dw, average, daverage;
};

LagStep Advance(double w, double dw, double u, double h, double tau) {
  if (tau <= kIdealLag) return {u, 0, u, 0};
  const double e = LagDecay(h, tau);
  const double de = e * h / (tau * tau);
  const double g = tau / h * (1 - e);         // the average of exp(-s / tau) over [0, h)
  const double dg = (1 - e) / h - e / tau;
  return {Lagged(w, u, e), dw * e + (w - u) * de, Lagged(w, u, g), dw * g + (w - u) * dg};
}

}  // namespace

void WheelTorques::Update(const LogData& log, double time_constant, const SavitzkyGolay* sg) {
  tau = time_constant;
  const int n = log.size();
  w1.assign(n, 0), w2.assign(n, 0), dw1.assign(n, 0), dw2.assign(n, 0);
  std::vector<double> a1(n, 0), a2(n, 0), da1(n, 0), da2(n, 0);  // period averages
  for (const auto& [first, last] : log.segments) {
    w1[first] = log.u1(first), w2[first] = log.u2(first);
    for (int k = first; k + 1 < last; ++k) {
      const LagStep s1 = Advance(w1[k], dw1[k], log.u1(k), log.h(k), tau);
      const LagStep s2 = Advance(w2[k], dw2[k], log.u2(k), log.h(k), tau);
      w1[k + 1] = s1.w, dw1[k + 1] = s1.dw, a1[k] = s1.average, da1[k] = s1.daverage;
      w2[k + 1] = s2.w, dw2[k + 1] = s2.dw, a2[k] = s2.average, da2[k] = s2.daverage;
    }
  }
  if (sg == nullptr) return;
  filtered1.assign(n, 0), filtered2.assign(n, 0), dfiltered1.assign(n, 0), dfiltered2.assign(n, 0);
  const int h = sg->half();
  for (const auto& [first, last] : log.segments) {
    for (int k = first + h; k + h < last; ++k) {
      filtered1[k] = sg->HeldAverage(a1, k), dfiltered1[k] = sg->HeldAverage(da1, k);
      filtered2[k] = sg->HeldAverage(a2, k), dfiltered2[k] = sg->HeldAverage(da2, k);
    }
  }
}

}  // namespace twbmr
