// A robot's sample clock: the controller runs at t_k = k Ts, or, on a clock
// that jitters, at t_k = k Ts + d_k with d_0 = 0 and d_k uniform in
// [-jitter, jitter], each from its own SplitMix64 stream. The controller's
// discrete-time parts keep the nominal Ts, as firmware does; the plant
// integrates over the true period t_k+1 - t_k. Logs (`twbmr log`) use it;
// a job's scenarios run on the grid.
#pragma once

#include <cstdint>

#include "core/random.h"

namespace twbmr {

struct ClockModel {
  double jitter = 0;       // s; below Ts / 2, so that time increases
  std::uint64_t seed = 1;  // the jitter's stream
};

class SampleClock {
 public:
  explicit SampleClock(const ClockModel& m) : jitter_(m.jitter), rng_(m.seed) {}

  bool jittered() const { return jitter_ > 0; }
  // d_k for k = 1, 2, ... in turn.
  double NextOffset() { return jitter_ * (2 * rng_.Uniform() - 1); }

 private:
  double jitter_;
  SplitMix64 rng_;
};

}  // namespace twbmr
