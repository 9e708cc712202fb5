// A known excitation added to the controller's torques for identification
// experiments: a multisine per input, evaluated at the sample times
// and held like the torques, so the log records exactly what was applied.
#pragma once

#include <cmath>

namespace twbmr {

// Sum of `components` cosines with frequencies spread linearly over
// [f_min, f_max] Hz and Schroeder phases (a low crest factor for a flat
// spectrum). Each component has amplitude amplitude / sqrt(components), so the
// sum has the RMS of a sine of that amplitude. Amplitude 0 means none.
struct Multisine {
  double amplitude = 0;  // N m
  double f_min = 0.2;    // Hz
  double f_max = 5.0;    // Hz
  int components = 10;

  double At(double t) const {
    if (amplitude == 0) return 0.0;
    const double a = amplitude / std::sqrt(static_cast<double>(components));
    double sum = 0;
    for (int i = 0; i < components; ++i) {
      const double f = components == 1 ? f_min : f_min + (f_max - f_min) * i / (components - 1);
      const double phase = -M_PI * i * (i + 1) / components;  // Schroeder
      sum += a * std::cos(2 * M_PI * f * t + phase);
    }
    return sum;
  }
};

struct Excitation {
  Multisine u1;  // on T_L + T_R (pitch and forward motion)
  Multisine u2;  // on T_R - T_L (heading)

  bool active() const { return u1.amplitude != 0 || u2.amplitude != 0; }
};

}  // namespace twbmr
