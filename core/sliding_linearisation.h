// The balancing loop on its sliding manifold, linearised about the upright
// equilibrium: with the integral and terminal terms off (c1 = c2 = c4 = 0)
// and S held at 0 by a fast reaching law, the hold reference gives
//   alpha_dot = -c3 alpha - rho (kx x + v),          rho = gamma / zeta,
// and R times the first equation of motion plus the second one, in which the
// torque and the bearing friction cancel, gives
//   A v_dot + B alpha_ddot = m_p g L alpha,           A = R a11 + a12, B = R a12 + a22.
// Together, x, v and alpha follow a third-order linear system with the
// characteristic polynomial s^3 + a2 s^2 + a1 s + a0, where
//   a1 = rho m_p g L / (A - B rho),  a0 = kx a1,  a2 = (c3 A - B rho kx) / (A - B rho).
// Three gains (kx, rho, c3) reach every polynomial: this is how far the
// linear design can go, and why settling time and overshoot trade (reports/paper/README.md).
#pragma once

#include "core/gains.h"
#include "core/plant_model.h"

namespace twbmr {

struct BalancingPolynomial {
  double a2 = 0, a1 = 0, a0 = 0;  // s^3 + a2 s^2 + a1 s + a0
};

// A and B of the torque-free combination of the equations at tilt alpha
// (upright by default, where the linearisation lives).
inline void TorqueFreeInertias(const PlantParams& p, double* A, double* B, double alpha = 0) {
  const Mechanics<double> m = ComputeMechanics(p, alpha, 0.0, 0.0, 0.0);
  *A = p.R * m.a11 + m.a12;
  *B = p.R * m.a12 + m.a22;
}

// The gamma/zeta at which the u1 denominator zeta g1 + gamma g2 (proportional
// to B rho - A) vanishes at tilt alpha: A/B, 2.10 upright and 1.56 at 1 rad
// for the paper's robot, since a12 = m_p L cos(alpha) shrinks A faster than B.
// A design with a larger rho has its control law change sign before the body
// is upright, so the fast placements of the linear design fall from 1 rad.
inline double SingularRho(const PlantParams& p, double alpha) {
  double A = 0, B = 0;
  TorqueFreeInertias(p, &A, &B, alpha);
  return A / B;
}

inline BalancingPolynomial BalancingPolynomialOf(const PlantParams& p, const Gains& g) {
  double A = 0, B = 0;
  TorqueFreeInertias(p, &A, &B);
  const double rho = g.gamma / g.zeta;
  const double D = A - B * rho;  // zero where zeta g1 + gamma g2 vanishes upright
  BalancingPolynomial c;
  c.a1 = rho * p.m_p * p.g * p.L / D;
  c.a0 = g.kx * c.a1;
  c.a2 = (g.c3 * A - B * rho * g.kx) / D;
  return c;
}

// The gains with kx, gamma (zeta kept) and c3 chosen for the polynomial c.
inline Gains PlaceBalancingPoles(const PlantParams& p, Gains g, const BalancingPolynomial& c) {
  double A = 0, B = 0;
  TorqueFreeInertias(p, &A, &B);
  const double mgL = p.m_p * p.g * p.L;
  const double rho = c.a1 * A / (mgL + c.a1 * B);
  g.kx = c.a0 / c.a1;
  g.gamma = rho * g.zeta;
  g.c3 = (c.a2 * (A - B * rho) + B * rho * g.kx) / A;
  return g;
}

}  // namespace twbmr
