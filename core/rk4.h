// The one integrator of the plant: classic RK4 with the controls held over
// the step (docs/model.md §5).
#pragma once

#include <utility>

#include "core/plant_model.h"

namespace twbmr {

// One classic RK4 step of the plant (docs/model.md §5), templated on the scalar so
// that identification (ceres::Jet) integrates exactly the model the tuner
// simulates. inputs(tau) gives (u1, u2) at a stage time: the held torques,
// plus a disturbance where the scenario has one.
// S is the state's container (StateT<T>, or the lanes').
template <typename T, class S, class Inputs>
S Rk4Step(const PlantParamsT<T>& p, const S& s, double t, double h, const Inputs& inputs) {
  const auto f = [&](const S& x, double tau) {
    const auto [u1, u2] = inputs(tau);
    return StateDerivative(p, x, u1, u2);
  };
  const S k1 = f(s, t);
  const S k2 = f(S(s + T(0.5 * h) * k1), t + 0.5 * h);
  const S k3 = f(S(s + T(0.5 * h) * k2), t + 0.5 * h);
  const S k4 = f(S(s + T(h) * k3), t + h);
  return s + T(h / 6.0) * (k1 + T(2) * k2 + T(2) * k3 + k4);
}

// Torques held constant over the step, as a log records them.
template <typename T>
struct HeldInputs {
  T u1, u2;
  std::pair<T, T> operator()(double /*tau*/) const { return {u1, u2}; }
};

}  // namespace twbmr
