// The options and outputs of the sampled hybrid controller of docs/model.md §3:
// backstepping kinematics (eq. 40), two-layer fast terminal SMC for u1
// (eqs. 45-47) and conventional SMC for u2 (eqs. 52-56); the HSMC baseline
// drops the terminal terms. Its law is in core/lane_controller-inl.h; the
// exported C controller (io/c_controller.cc) writes the same law out.
#pragma once

#include <optional>
#include <string>

#include "core/gains.h"
#include "core/lowpass.h"
#include "core/reference.h"
#include "core/state.h"

namespace twbmr {

enum class ControllerType { kFtsmc, kHsmc };

// The names jobs and gain files give the controllers.
inline const char* ControllerTypeName(ControllerType t) { return t == ControllerType::kFtsmc ? "ftsmc" : "hsmc"; }
// ftsmc or hsmc; false for anything else.
inline bool ParseControllerType(const std::string& name, ControllerType* out) {
  if (name != "ftsmc" && name != "hsmc") return false;
  *out = name == "ftsmc" ? ControllerType::kFtsmc : ControllerType::kHsmc;
  return true;
}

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

  // Whether the options make a controller; when not, the key ("eps",
  // "lowpass.v") and what is wrong with it. Every reader of options (a job,
  // a gain file, the Python module) checks them with this.
  bool IsValid(std::string* key, std::string* error) const;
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

}  // namespace twbmr
