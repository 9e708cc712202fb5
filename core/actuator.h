// The motor's lag (docs/model.md §12): the torque a
// wheel receives follows the commanded one as a first-order lag of time
// constant tau. Over [t_k, t_k+1) the plant receives, on u1 and u2 alike,
//   w(t) = u_k + (w_k - u_k) exp(-(t - t_k) / tau),   w_0 = 0,
// evaluated at every RK4 stage time; tau = 0 is the ideal actuator, w = u_k.
#pragma once

namespace twbmr {

struct ActuatorModel {
  double time_constant = 0;  // s; 0: ideal
};

}  // namespace twbmr
