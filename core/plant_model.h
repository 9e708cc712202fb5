// The Lagrangian model of docs/model.md §1 (paper eqs. 26-30, typos corrected), as free
// functions templated on the scalar: double for simulation and tuning,
// ceres::Jet for identification.
#pragma once

#include <cmath>

#include "core/plant_params.h"
#include "core/state.h"

namespace twbmr {

// Inertia entries and the non-input terms of the three equations of motion
//   a11 v_dot + a12 alpha_ddot + n1 = u1 / R
//   a12 v_dot + a22 alpha_ddot + n2 = -u1
//   a33 beta_ddot + n3              = (D / (2R)) u2
template <typename T>
struct Mechanics {
  T a11, a12, a22, a33;
  T n1, n2, n3;
};

// The paper's eq. (30): alpha_ddot = f1 + g1 u1, v_dot = f2 + g2 u1,
// beta_ddot = f3 + g3 u2.
template <typename T>
struct AffineDynamics {
  T f1, g1, f2, g2, f3, g3;
};

// Only alpha, v, alpha_dot and beta_dot enter the dynamics.
template <typename T>
Mechanics<T> ComputeMechanics(const PlantParamsT<T>& p, const T& alpha, const T& v, const T& alpha_dot,
                              const T& beta_dot) {
  using std::cos;
  using std::sin;
  const T sa = sin(alpha);
  const T ca = cos(alpha);
  const T E = p.I_C - p.I_A - p.m_p * p.L * p.L;
  const T R2 = p.R * p.R;
  const T D2 = p.D * p.D;
  Mechanics<T> m;
  m.a11 = p.m_p + T(2) * p.m_w + T(2) * p.J / R2;
  m.a12 = p.m_p * p.L * ca;
  m.a22 = p.I_B + p.m_p * p.L * p.L;
  m.a33 = p.I_C + T(2) * p.K + p.m_w * D2 / T(2) + p.J * D2 / (T(2) * R2) - E * sa * sa;
  m.n1 = -p.m_p * p.L * sa * (alpha_dot * alpha_dot + beta_dot * beta_dot) + (T(2) * p.c / R2) * v -
         (T(2) * p.c / p.R) * alpha_dot;
  m.n2 = E * beta_dot * beta_dot * sa * ca - (T(2) * p.c / p.R) * v + T(2) * p.c * alpha_dot -
         p.m_p * p.g * p.L * sa;
  m.n3 = p.m_p * p.L * beta_dot * v * sa - T(2) * E * alpha_dot * beta_dot * sa * ca +
         (D2 * p.c / (T(2) * R2)) * beta_dot;
  return m;
}

template <typename T>
AffineDynamics<T> AffineFromMechanics(const PlantParamsT<T>& p, const Mechanics<T>& m) {
  const T det = m.a11 * m.a22 - m.a12 * m.a12;
  AffineDynamics<T> a;
  a.f1 = (m.a12 * m.n1 - m.a11 * m.n2) / det;
  a.g1 = -(m.a11 + m.a12 / p.R) / det;
  a.f2 = (m.a12 * m.n2 - m.a22 * m.n1) / det;
  a.g2 = (m.a22 / p.R + m.a12) / det;
  a.f3 = -m.n3 / m.a33;
  a.g3 = p.D / (T(2) * p.R * m.a33);
  return a;
}

// S is the state's container: StateT<T>, or the lanes' (core/lanes.h).
template <typename T, class S>
AffineDynamics<T> ComputeAffineDynamics(const PlantParamsT<T>& p, const S& s) {
  return AffineFromMechanics(p, ComputeMechanics(p, s[kAlpha], s[kV], s[kAlphaDot], s[kBetaDot]));
}

// ds/dt for wheel-torque sums u1 = T_L + T_R and u2 = T_R - T_L (N m).
template <typename T, class S>
S StateDerivative(const PlantParamsT<T>& p, const S& s, const T& u1, const T& u2) {
  using std::cos;
  using std::sin;
  const AffineDynamics<T> a = ComputeAffineDynamics(p, s);
  S ds;
  ds[kX] = s[kV] * cos(s[kBeta]);
  ds[kY] = s[kV] * sin(s[kBeta]);
  ds[kBeta] = s[kBetaDot];
  ds[kAlpha] = s[kAlphaDot];
  ds[kV] = a.f2 + a.g2 * u1;
  ds[kAlphaDot] = a.f1 + a.g1 * u1;
  ds[kBetaDot] = a.f3 + a.g3 * u2;
  return ds;
}

// Kinetic plus potential energy, 1/2 qd' M qd + m_p g L cos(alpha) with
// qd = (v, alpha_dot, beta_dot); conserved when c = 0 and no torque acts.
template <typename T>
T Energy(const PlantParamsT<T>& p, const StateT<T>& s) {
  using std::cos;
  const Mechanics<T> m = ComputeMechanics(p, s[kAlpha], s[kV], s[kAlphaDot], s[kBetaDot]);
  const T v = s[kV];
  const T w = s[kAlphaDot];
  const T b = s[kBetaDot];
  const T kinetic = T(0.5) * (m.a11 * v * v + T(2) * m.a12 * v * w + m.a22 * w * w + m.a33 * b * b);
  return kinetic + p.m_p * p.g * p.L * cos(s[kAlpha]);
}

}  // namespace twbmr
