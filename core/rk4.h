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
template <typename T, class Inputs>
StateT<T> Rk4Step(const PlantParamsT<T>& p, const StateT<T>& s, double t, double h, const Inputs& inputs) {
  const auto f = [&](const StateT<T>& x, double tau) {
    const auto [u1, u2] = inputs(tau);
    return StateDerivative(p, x, u1, u2);
  };
  const StateT<T> k1 = f(s, t);
  const StateT<T> k2 = f(StateT<T>(s + T(0.5 * h) * k1), t + 0.5 * h);
  const StateT<T> k3 = f(StateT<T>(s + T(0.5 * h) * k2), t + 0.5 * h);
  const StateT<T> k4 = f(StateT<T>(s + T(h) * k3), t + h);
  return s + T(h / 6.0) * (k1 + T(2) * k2 + T(2) * k3 + k4);
}

// Torques held constant over the step, as a log records them.
template <typename T>
struct HeldInputs {
  T u1, u2;
  std::pair<T, T> operator()(double /*tau*/) const { return {u1, u2}; }
};

}  // namespace twbmr
