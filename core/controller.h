// The sampled hybrid controller of docs/model.md §3: backstepping kinematics (eq. 40),
// two-layer fast terminal SMC for u1 (eqs. 45-47) and conventional SMC for u2
// (eqs. 52-56); the HSMC baseline drops the terminal terms.
#pragma once

#include <optional>

#include "core/gains.h"
#include "core/lowpass.h"
#include "core/plant_params.h"
#include "core/reference.h"
#include "core/state.h"

namespace twbmr {

enum class ControllerType { kFtsmc, kHsmc };

struct ControllerOptions {
  ControllerType type = ControllerType::kFtsmc;
  double Ts = 1e-3;        // s, sample period
  int substeps = 1;        // RK4 steps of the plant per sample
  int q1 = 5, p1 = 7;      // exponent q1/p1 of the terminal term of S_x (odd, q < p)
  int q2 = 5, p2 = 7;      // exponent q2/p2 of the terminal term of S_alpha
  double eps = 1e-3;       // guard of dpow() against the singularity at e = 0
  double boundary_layer = 0;          // phi; 0 keeps sgn(), > 0 uses clamp(S/phi, -1, 1)
  std::optional<double> torque_limit; // N m per wheel; none when empty
  LowpassCutoffs lowpass{};           // Hz per state channel of the measurement filter; 0: unfiltered
};

// What the controller remembers between samples.
struct ControllerState {
  double e_x1 = 0;         // integral of V_r - v (m)
  double e_beta1 = 0;      // integral of beta_dot_r - beta_dot (rad)
  double V_r_prev = 0;     // V_r of the previous sample, for the backward difference
  double beta_dot_r_prev = 0;
  bool has_prev = false;   // false at k = 0: the reference derivatives are zero there
};

// What one sample of the controller computes.
struct ControlOutput {
  double u1 = 0, u2 = 0;    // N m, after the torque clamp
  double T_L = 0, T_R = 0;  // N m, per wheel, after the clamp
  double e_x = 0, e_y = 0, e_beta = 0;  // tracking errors (eq. 31), e_beta wrapped to (-pi, pi]
  double V_r = 0, beta_dot_r = 0;       // kinematic references (eq. 40)
  double S = 0, S_beta = 0;             // sliding variables (eqs. 46, 52)
  bool singular = false;                // |zeta g1 + gamma g2| < 1e-12
};

// Splits u1, u2 into wheel torques, clamps them to the limit (if any) and
// stores what the plant receives in out (u1, u2, T_L, T_R).
void ApplyTorques(double u1, double u2, const std::optional<double>& torque_limit, ControlOutput* out);

// Tracking errors in the robot frame (eq. 31), e_beta wrapped to (-pi, pi].
struct TrackingErrors {
  double e_x, e_y, e_beta;
};
TrackingErrors ComputeTrackingErrors(const State& s, const ReferenceSample& ref);

// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

class Controller {
 public:
  Controller(const PlantParams& nominal, const Gains& gains, const ControllerOptions& options);

  // Torques for the measured state s and reference at one sample; advances the
  // controller state by forward Euler after the torques are computed.
  ControlOutput Step(const State& s, const ReferenceSample& ref, ControllerState* state) const;


 private:
  double Switch(double s) const;  // sgn(s), or its boundary-layer saturation

  const PlantParams nominal_;
  const Gains gains_;
  const ControllerOptions options_;
  const double r1_, r2_;  // q1/p1 and q2/p2
  const double c2_, c4_;  // terminal gains, zero for HSMC
};

}  // namespace twbmr
