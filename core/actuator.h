// The motor's lag (docs/model.md §12): the torque a
// wheel receives follows the commanded one as a first-order lag of time
// constant tau. Over [t_k, t_k+1) the plant receives, on u1 and u2 alike,
//   w(t) = u_k + (w_k - u_k) exp(-(t - t_k) / tau),   w_0 = 0,
// evaluated at every RK4 stage time; tau = 0 is the ideal actuator, w = u_k.
#pragma once

#include <cmath>

namespace twbmr {

struct ActuatorModel {
  double time_constant = 0;  // s; 0: ideal
};

class Actuator {
 public:
  Actuator(const ActuatorModel& m, double Ts)
      : tau_(m.time_constant), decay_per_sample_(tau_ > 0 ? std::exp(-Ts / tau_) : 0.0) {}

  bool ideal() const { return tau_ <= 0; }

  // What the wheels receive dt after the sample, for the command (u1, u2).
  double Received(double w, double u, double dt) const { return ideal() ? u : u + (w - u) * std::exp(-dt / tau_); }
  double u1_at(double u1, double dt) const { return Received(w1_, u1, dt); }
  double u2_at(double u2, double dt) const { return Received(w2_, u2, dt); }

  // w_{k+1}, at the end of the sample period that held (u1, u2).
  void Advance(double u1, double u2) {
    if (ideal()) return;
    w1_ = u1 + (w1_ - u1) * decay_per_sample_;
    w2_ = u2 + (w2_ - u2) * decay_per_sample_;
  }
  // The same after a period of h seconds (a clock that jitters).
  void AdvanceOver(double u1, double u2, double h) {
    if (ideal()) return;
    w1_ = Received(w1_, u1, h);
    w2_ = Received(w2_, u2, h);
  }

 private:
  double tau_;
  double decay_per_sample_;
  double w1_ = 0, w2_ = 0;  // w_k of u1 and u2
};

}  // namespace twbmr
