// External disturbance on an input channel (docs/model.md §4).
#pragma once

#include <cmath>

namespace twbmr {

enum class Channel { kU1, kU2 };

// d(t) = amplitude sin(frequency t + phase), frequency in rad/s, added to the
// chosen input inside the plant; the controller does not see it. Amplitude 0
// means no disturbance.
struct Disturbance {
  Channel channel = Channel::kU1;
  double amplitude = 0;  // N m
  double frequency = 0;  // rad/s
  double phase = 0;      // rad

  double At(double t) const { return amplitude == 0 ? 0.0 : amplitude * std::sin(frequency * t + phase); }
};

}  // namespace twbmr
