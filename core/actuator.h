// The motor's lag (docs/model.md §12): the torque a
// wheel receives follows the commanded one as a first-order lag of time
// constant tau. Over [t_k, t_k+1) the plant receives, on u1 and u2 alike,
//   w(t) = u_k + (w_k - u_k) exp(-(t - t_k) / tau),   w_0 = 0,
// evaluated at every RK4 stage time; tau = 0 is the ideal actuator, w = u_k.
#pragma once

#include <cmath>

namespace twbmr {

// The lag's one rule, for every scalar the model is computed in (double,
// ceres::Jet for identification, a lane vector for the batched loop):
// the decay exp(-s / tau) a time s after the sample,
template <class T>
T LagDecay(double s, const T& tau) {
  using std::exp;
  return exp(T(-s) / tau);
}

// and the torque received there, from w at the sample towards the held
// command u.
template <class T>
T Lagged(const T& w, const T& u, const T& decay) {
  return u + (w - u) * decay;
}

// RK4 asks for the torques at the sample, half a step after it and a step
// after it (per substep): a time s after the sample is this many half steps.
inline int HalfStepsAfterSample(double s, double half_step) { return static_cast<int>(std::lround(s / half_step)); }

struct ActuatorModel {
  double time_constant = 0;  // s; 0: ideal
};

}  // namespace twbmr
