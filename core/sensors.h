// What the controller sees on a robot (docs/model.md §10): each state channel
// measured with a constant bias and Gaussian noise, handed over `delay`
// samples late. Wheel encoders (§13), where the robot has them, give v and
// beta_dot from their counts instead. Plant, metrics and the fall test keep
// the true state.
#pragma once

#include <array>
#include <cstdint>

#include "core/state.h"

namespace twbmr {

struct SensorModel {
  std::array<double, kStateSize> noise{};  // std per sample, in the state's order and units
  std::array<double, kStateSize> bias{};   // constant offsets
  int delay = 0;                           // whole samples
  std::uint64_t seed = 1;                  // the noise stream
  bool present = false;                    // false: the controller sees the true state
  int encoder_counts = 0;                  // counts per wheel revolution; 0: v and beta_dot measured directly
};

}  // namespace twbmr
