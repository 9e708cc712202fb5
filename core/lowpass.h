// The controller's measurement filter (docs/model.md §12): a first-order
// low-pass per state channel, with the cutoff in Hz, discretised at the
// sample period as
//   a_i = 1 - exp(-2 pi f_i Ts),   y_0 = h_0,   y_k = y_{k-1} + a_i (h_k - y_{k-1}),
// on what the controller is handed at sample k (the late measurement, or the
// true state without sensors). A channel without a cutoff passes unchanged.
#pragma once

#include <array>
#include <cmath>

#include "core/state.h"

namespace twbmr {

// Cutoffs in Hz by state channel; 0: that channel is not filtered.
using LowpassCutoffs = std::array<double, kStateSize>;

inline bool AnyLowpass(const LowpassCutoffs& f) {
  for (const double c : f) {
    if (c > 0) return true;
  }
  return false;
}

// The Nyquist rate 1/(2 Ts) of sample period Ts, Hz: every cutoff must be below it.
inline double NyquistRate(double Ts) { return 0.5 / Ts; }

// The first channel whose cutoff is at or above the Nyquist rate of Ts, -1 for none.
inline int ChannelAtNyquist(const LowpassCutoffs& f, double Ts) {
  for (int i = 0; i < kStateSize; ++i) {
    if (f[i] >= NyquistRate(Ts)) return i;
  }
  return -1;
}

// The filter's coefficient a_i for cutoff f (Hz) at sample period Ts.
inline double LowpassCoefficient(double f, double Ts) { return f > 0 ? 1 - std::exp(-2 * M_PI * f * Ts) : 1.0; }

// One step of a filtered channel, y_k = y_(k-1) + a (h_k - y_(k-1)), for a
// double or a vector of lanes (y_0 = h_0 is the caller's). The exported C
// controller writes the same recursion (io/c_controller.cc), and
// `twbmr export --check` runs it in the loop against this one.
template <typename T>
T LowpassStep(const T& y, const T& h, const T& a) {
  return y + a * (h - y);
}

}  // namespace twbmr
