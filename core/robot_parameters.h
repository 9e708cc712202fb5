// The parameters of a robot that identification estimates and uncertainty
// draws: the plant's twelve (in the order of kPlantParamNames), the sensors'
// biases on the channels identification fits (docs/model.md §10), the
// actuator's time constant (§12), its motor's stall torque and no-load speed
// and its gearbox's Coulomb friction (§13), as one index space.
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
  kMotorStall,
  kMotorNoLoad,
  kFrictionCoulomb,
  kNumRobotParams
};
inline constexpr int kNumBiases = kActuatorTau - kBiasAlpha;
// The state channel (index into State) of each bias.
inline constexpr int kBiasStateIndex[kNumBiases] = {3, 4, 5, 6};  // alpha, v, alpha_dot, beta_dot
inline constexpr const char* kBiasChannelNames[kNumBiases] = {"alpha", "v", "alpha_dot", "beta_dot"};

// The motor's and the gearbox's parameters, which only a robot whose
// actuator names a motor or friction has.
inline bool IsDriveParam(int param) { return param >= kMotorStall && param < kNumRobotParams; }

// "m_p", "sensors.bias.alpha", "actuator.time_constant", "actuator.motor.stall_torque".
inline std::string RobotParamName(int param) {
  if (param < kNumPlantParams) return kPlantParamNames[param];
  if (param < kActuatorTau) return std::string("sensors.bias.") + kBiasChannelNames[param - kBiasAlpha];
  switch (param) {
    case kMotorStall: return "actuator.motor.stall_torque";
    case kMotorNoLoad: return "actuator.motor.no_load_speed";
    case kFrictionCoulomb: return "actuator.friction.coulomb";
    default: return "actuator.time_constant";
  }
}
// The index of a name, or -1.
inline int RobotParamIndex(const std::string& name) {
  for (int i = 0; i < kNumRobotParams; ++i) {
    if (name == RobotParamName(i)) return i;
  }
  return -1;
}

}  // namespace twbmr
