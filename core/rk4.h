// The one integrator of the plant: classic RK4 with the controls held over
// the step (docs/model.md §5).
#pragma once

#include <type_traits>
#include <utility>

#include "core/plant_model.h"

namespace twbmr {

// The torques inputs gives at a stage: inputs(x, tau) where they depend on
// the stage's state x too (a motor's back-EMF, a gearbox's friction), else
// inputs(tau).
template <class Inputs, class S>
auto StageInputs(const Inputs& inputs, const S& x, double tau) {
  if constexpr (std::is_invocable_v<const Inputs&, const S&, double>) {
    return inputs(x, tau);
  } else {
    return inputs(tau);
  }
}

// No quadrature beside the state.
struct NoStages {
  template <class S>
  void operator()(const S&, int) const {}
};

// One classic RK4 step of the plant (docs/model.md §5), templated on the scalar so
// that identification (ceres::Jet) integrates exactly the model the tuner
// simulates. inputs gives (u1, u2) at a stage (StageInputs): the held torques,
// through the actuator, plus a disturbance where the scenario has one.
// on_stage(x, m) sees the four stage states x in order, m = 0 .. 3, so that a
// quantity of the state (an encoder's angle) is integrated by the same rule,
// with the weights 1, 2, 2, 1 of kRk4Weights.
// S is the state's container (StateT<T>, or the lanes').
inline constexpr double kRk4Weights[4] = {1, 2, 2, 1};

template <typename T, class S, class Inputs, class OnStage = NoStages>
S Rk4Step(const PlantParamsT<T>& p, const S& s, double t, double h, const Inputs& inputs,
          OnStage&& on_stage = NoStages{}) {
  int m = 0;
  const auto f = [&](const S& x, double tau) {
    on_stage(x, m++);
    const auto [u1, u2] = StageInputs(inputs, x, tau);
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
