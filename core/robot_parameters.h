// The parameters of a robot that identification estimates and uncertainty
// draws: the plant's twelve (in the order of kPlantParamNames), the sensors'
// biases on the channels identification fits (docs/model.md §10) and the
// actuator's time constant (§12), as one index space.
#pragma once

#include <string>

#include "core/plant_params.h"
#include "core/state.h"

namespace twbmr {

enum RobotParam : int {
  kBiasAlpha = kNumPlantParams,
  kBiasV,
  kBiasAlphaDot,
  kBiasBetaDot,
  kActuatorTau,
  kNumRobotParams
};
inline constexpr int kNumBiases = kActuatorTau - kBiasAlpha;
// The state channel (index into State) of each bias.
inline constexpr int kBiasStateIndex[kNumBiases] = {3, 4, 5, 6};  // alpha, v, alpha_dot, beta_dot
inline constexpr const char* kBiasChannelNames[kNumBiases] = {"alpha", "v", "alpha_dot", "beta_dot"};

// "m_p", "sensors.bias.alpha", "actuator.time_constant".
inline std::string RobotParamName(int param) {
  if (param < kNumPlantParams) return kPlantParamNames[param];
  if (param < kActuatorTau) return std::string("sensors.bias.") + kBiasChannelNames[param - kBiasAlpha];
  return "actuator.time_constant";
}
// The index of a name, or -1.
inline int RobotParamIndex(const std::string& name) {
  for (int i = 0; i < kNumRobotParams; ++i) {
    if (name == RobotParamName(i)) return i;
  }
  return -1;
}

}  // namespace twbmr
