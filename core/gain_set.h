// What a tuning search sets and a gain file carries: the 13 gains, and the
// controller options a stage may free beside them, the boundary layer phi of
// the switching terms, the guard eps of the terminal terms and the cutoffs of
// the measurement filter.
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include "core/gains.h"
#include "core/scenario.h"

namespace twbmr {

struct GainSet {
  Gains gains;
  double boundary_layer = 0;
  double eps = 1e-3;
  LowpassCutoffs lowpass{};  // the measurement filter's cutoffs (Hz); 0: unfiltered
};

// Free-coordinate indices past the gains' (GainBound::gain_index): the two
// options, then the filter's cutoff of each state channel.
inline constexpr int kFreeBoundaryLayer = kNumGains;
inline constexpr int kFreeEps = kNumGains + 1;
inline constexpr int kFreeLowpass = kNumGains + 2;  // + channel index
inline constexpr int kNumFree = kFreeLowpass + kStateSize;

// The set's gains then its options, as one array indexed by a free
// coordinate's index (GainBound::gain_index).
inline std::array<double, kNumFree> FreeCoordinates(const GainSet& s) {
  std::array<double, kNumFree> a{};
  const std::array<double, kNumGains> g = s.gains.ToArray();
  std::copy(g.begin(), g.end(), a.begin());
  a[kFreeBoundaryLayer] = s.boundary_layer;
  a[kFreeEps] = s.eps;
  std::copy(s.lowpass.begin(), s.lowpass.end(), a.begin() + kFreeLowpass);
  return a;
}

// The job's name of a free coordinate: a gain, boundary_layer, eps or lowpass.<channel>.
inline std::string FreeName(int index) {
  if (index < kNumGains) return kGainNames[index];
  if (index == kFreeBoundaryLayer) return "boundary_layer";
  if (index == kFreeEps) return "eps";
  return std::string("lowpass.") + kStateNames[index - kFreeLowpass];
}

// The scenario run with the set's controller options.
inline Scenario WithOptions(Scenario sc, const GainSet& set) {
  sc.controller.boundary_layer = set.boundary_layer;
  sc.controller.eps = set.eps;
  sc.controller.lowpass = set.lowpass;
  return sc;
}

}  // namespace twbmr
