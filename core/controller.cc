#include "core/controller.h"

#include <algorithm>
#include <cmath>

#include "core/plant_model.h"
#include "core/sliding_terms.h"

namespace twbmr {

void ApplyTorques(double u1, double u2, const std::optional<double>& torque_limit, ControlOutput* out) {
  out->T_L = 0.5 * (u1 - u2);
  out->T_R = 0.5 * (u1 + u2);
  if (torque_limit) {
    out->T_L = std::clamp(out->T_L, -*torque_limit, *torque_limit);
    out->T_R = std::clamp(out->T_R, -*torque_limit, *torque_limit);
    // The clamped torques are what the plant receives.
    u1 = out->T_L + out->T_R;
    u2 = out->T_R - out->T_L;
  }
  out->u1 = u1;
  out->u2 = u2;
}

double WrapAngle(double a) {
  double w = std::remainder(a, 2.0 * M_PI);
  if (w <= -M_PI) w += 2.0 * M_PI;
  return w;
}

TrackingErrors ComputeTrackingErrors(const State& s, const ReferenceSample& ref) {
  const double beta = s[kBeta];
  const double dx = ref.x_d - s[kX];
  const double dy = ref.y_d - s[kY];
  return {std::cos(beta) * dx + std::sin(beta) * dy, -std::sin(beta) * dx + std::cos(beta) * dy,
          WrapAngle(ref.beta_d - beta)};
}

Controller::Controller(const PlantParams& nominal, const Gains& gains, const ControllerOptions& options)
    : nominal_(nominal),
      gains_(gains),
      options_(options),
      r1_(static_cast<double>(options.q1) / options.p1),
      r2_(static_cast<double>(options.q2) / options.p2),
      c2_(options.type == ControllerType::kHsmc ? 0.0 : gains.c2),
      c4_(options.type == ControllerType::kHsmc ? 0.0 : gains.c4) {}

double Controller::Switch(double s) const {
  const double phi = options_.boundary_layer;
  if (phi > 0) return std::clamp(s / phi, -1.0, 1.0);
  return Sign(s);
}

ControlOutput Controller::Step(const State& s, const ReferenceSample& ref, ControllerState* state) const {
  const Gains& k = gains_;
  const double Ts = options_.Ts;
  const double v = s[kV];
  const double beta_dot = s[kBetaDot];
  ControlOutput out;

  const TrackingErrors e = ComputeTrackingErrors(s, ref);
  out.e_x = e.e_x;
  out.e_y = e.e_y;
  out.e_beta = e.e_beta;

  // Backstepping kinematic law (eq. 40, corrected).
  const double Vd = ref.V_d;
  out.V_r = k.kx * out.e_x + beta_dot * out.e_y + Vd * std::cos(out.e_beta);
  out.beta_dot_r = ref.beta_dot_d +
                   (ref.V_d_dot * out.e_y + Vd * Vd * std::sin(out.e_beta) - Vd * beta_dot * out.e_x) /
                       (1.0 + (out.e_y * Vd) * (out.e_y * Vd)) +
                   k.kbeta * (out.e_beta + std::atan(out.e_y * Vd));

  // Backward differences over one sample; zero at the first sample.
  const double V_r_dot = state->has_prev ? (out.V_r - state->V_r_prev) / Ts : 0.0;
  const double beta_ddot_r = state->has_prev ? (out.beta_dot_r - state->beta_dot_r_prev) / Ts : 0.0;

  const AffineDynamics<double> a = ComputeAffineDynamics(nominal_, s);

  // Two-layer fast terminal sliding surface (eqs. 45-46) and the law for u1 (eq. 47).
  const double e_alpha = -s[kAlpha];
  const double e_alpha_dot = -s[kAlphaDot];
  const double e_x1 = state->e_x1;
  const double e_x1_dot = out.V_r - v;
  const double eps = options_.eps;
  const double S_x = e_x1_dot + k.c1 * e_x1 + c2_ * Sig(e_x1, r1_);
  const double S_alpha = e_alpha_dot + k.c3 * e_alpha + c4_ * Sig(e_alpha, r2_);
  out.S = k.zeta * S_alpha + k.gamma * S_x;
  const double den = k.zeta * a.g1 + k.gamma * a.g2;
  double u1 = 0;
  if (std::abs(den) < 1e-12) {
    out.singular = true;
    u1 = std::nan("");
  } else {
    u1 = (k.zeta * (-a.f1 + k.c3 * e_alpha_dot + c4_ * DPow(e_alpha, r2_, eps) * e_alpha_dot) +
          k.gamma * (V_r_dot - a.f2 + k.c1 * e_x1_dot + c2_ * DPow(e_x1, r1_, eps) * e_x1_dot) +
          k.k1 * Switch(out.S) + k.k2 * out.S) /
         den;
  }

  // Conventional SMC for the heading (eqs. 52-56).
  const double e_beta1_dot = out.beta_dot_r - beta_dot;
  out.S_beta = e_beta1_dot + k.c5 * state->e_beta1;
  double u2 = (beta_ddot_r - a.f3 + k.c5 * e_beta1_dot + k.k3 * Switch(out.S_beta) + k.k4 * out.S_beta) / a.g3;

  ApplyTorques(u1, u2, options_.torque_limit, &out);

  // Forward Euler on the controller's integral states, after the torques.
  state->e_x1 += Ts * e_x1_dot;
  state->e_beta1 += Ts * e_beta1_dot;
  state->V_r_prev = out.V_r;
  state->beta_dot_r_prev = out.beta_dot_r;
  state->has_prev = true;
  return out;
}

}  // namespace twbmr
