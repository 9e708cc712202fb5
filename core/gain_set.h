// What a tuning search sets and a gain file carries (SPEC §8): the 13 gains,
// and the two controller options a stage may free beside them, the boundary
// layer phi of the switching terms and the guard eps of the terminal terms.
#pragma once

#include "core/gains.h"
#include "core/scenario.h"

namespace twbmr {

struct GainSet {
  Gains gains;
  double boundary_layer = 0;
  double eps = 1e-3;
};

// Free-coordinate indices past the gains' (GainBound::gain_index).
inline constexpr int kFreeBoundaryLayer = kNumGains;
inline constexpr int kFreeEps = kNumGains + 1;

// The scenario run with the set's controller options.
inline Scenario WithOptions(Scenario sc, const GainSet& set) {
  sc.controller.boundary_layer = set.boundary_layer;
  sc.controller.eps = set.eps;
  return sc;
}

}  // namespace twbmr
