#include "core/plant_model.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/disturbance.h"
#include "core/rk4.h"
#include "core/simulator.h"

namespace twbmr {
namespace {

TEST(Plant, ConservesEnergyWithoutFrictionOrTorque) {
  PlantParams p;
  p.c = 0;
  State s;
  s << 0.1, -0.2, 0.3, 0.4, 0.5, -0.8, 1.2;  // tilted, moving, pitching and yawing
  const double e0 = Energy(p, s);
  const double h = 1e-4;
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {  // 2 s
    s = Rk4Step(p, s, k * h, h, HeldInputs<double>{0.0, 0.0});
    worst = std::max(worst, std::abs(Energy(p, s) - e0) / std::abs(e0));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NE(s[kAlpha], 0.4);  // it really moved
}

TEST(Plant, FrictionDissipatesEnergy) {
  PlantParams p;  // c = 0.7
  State s;
  s << 0, 0, 0, 0.2, 0.5, -0.8, 1.2;
  const double e0 = Energy(p, s);
  for (int k = 0; k < 1000; ++k) s = Rk4Step(p, s, k * 1e-4, 1e-4, HeldInputs<double>{0.0, 0.0});
  EXPECT_LT(Energy(p, s), e0 - 1e-3);
}

// The robot's energy written out here from the Lagrangian of docs/model.md §1, not
// with the model's own inertia entries: kinetic 1/2 qd' M qd with
// qd = (v, alpha_dot, beta_dot), plus the body's potential m_p g L cos(alpha).
double LagrangianEnergy(const PlantParams& p, const State& s) {
  const double v = s[kV], w = s[kAlphaDot], b = s[kBetaDot], ca = std::cos(s[kAlpha]), sa = std::sin(s[kAlpha]);
  const double m_v = p.m_p + 2 * p.m_w + 2 * p.J / (p.R * p.R);
  const double m_yaw = p.I_C + 2 * p.K + p.m_w * p.D * p.D / 2 + p.J * p.D * p.D / (2 * p.R * p.R) -
                       (p.I_C - p.I_A - p.m_p * p.L * p.L) * sa * sa;
  const double kinetic = 0.5 * (m_v * v * v + 2 * p.m_p * p.L * ca * v * w + (p.I_B + p.m_p * p.L * p.L) * w * w +
                                m_yaw * b * b);
  return kinetic + p.m_p * p.g * p.L * ca;
}

// Power into the robot: each wheel torque acts on the wheel's rotation
// relative to the body, v/R -+ yaw term - alpha_dot, and the bearings
// dissipate c times that relative speed squared, per wheel.
double NetPower(const PlantParams& p, const State& s, double u1, double u2) {
  const double relative = s[kV] / p.R - s[kAlphaDot];  // mean wheel speed relative to the body
  const double yaw = p.D / (2 * p.R) * s[kBetaDot];    // half the wheels' speed difference
  return u1 * relative + u2 * yaw - 2 * p.c * (relative * relative + yaw * yaw);
}

TEST(Plant, EnergyChangesByTheWorkOfTheTorquesLessTheBearingFriction) {
  PlantParams p;  // c = 0.7
  p.I_A = 0.05;   // a body that is not symmetric, so the yaw inertia varies with the tilt
  const double u1 = 3.0, u2 = -2.0;
  State s;
  s << 0.1, -0.2, 0.3, 0.4, 0.5, -0.8, 1.2;
  const double h = 1e-4;
  const double e0 = LagrangianEnergy(p, s);
  double work = 0;  // trapezoid rule over the steps
  for (int k = 0; k < 5000; ++k) {  // 0.5 s
    const double before = NetPower(p, s, u1, u2);
    s = Rk4Step(p, s, k * h, h, HeldInputs<double>{u1, u2});
    work += 0.5 * h * (before + NetPower(p, s, u1, u2));
  }
  const double change = LagrangianEnergy(p, s) - e0;
  EXPECT_GT(std::abs(change), 1.0);  // torques and friction moved it far
  EXPECT_NEAR(change, work, 1e-6 * std::abs(change));
}

TEST(Plant, LinearisationAtUprightMatchesTheHandLinearisedEquations) {
  const PlantParams p;
  // docs/model.md §1 at alpha = 0 with small rates: sin(alpha) ~ alpha, products of
  // rates vanish. M0 [v_dot, alpha_ddot] = -F [v, alpha, alpha_dot] + G u1.
  const double mL = p.m_p * p.L, c = p.c, R = p.R;
  Eigen::Matrix2d M0;
  M0 << p.m_p + 2 * p.m_w + 2 * p.J / (R * R), mL, mL, p.I_B + mL * p.L;
  Eigen::Matrix<double, 2, 3> F;
  F << 2 * c / (R * R), 0, -2 * c / R, -2 * c / R, -mL * p.g, 2 * c;
  const Eigen::Matrix<double, 2, 3> rows = -M0.inverse() * F;
  const Eigen::Vector2d gain = M0.inverse() * Eigen::Vector2d(1 / R, -1);
  const double yaw_inertia = p.I_C + 2 * p.K + p.m_w * p.D * p.D / 2 + p.J * p.D * p.D / (2 * R * R);

  // The model's Jacobian by central differences about upright.
  const double d = 1e-6;
  const auto column = [&](int i, double u1, double u2) {
    State e = State::Zero();
    if (i >= 0) e[i] = d;
    return ((StateDerivative(p, State(e), u1, u2) - StateDerivative(p, State(-e), -u1, -u2)) / (2 * d)).eval();
  };
  const int vars[3] = {kV, kAlpha, kAlphaDot};
  for (int j = 0; j < 3; ++j) {
    const State col = column(vars[j], 0, 0);
    EXPECT_NEAR(col[kV], rows(0, j), 1e-6 * (1 + std::abs(rows(0, j)))) << j;
    EXPECT_NEAR(col[kAlphaDot], rows(1, j), 1e-6 * (1 + std::abs(rows(1, j)))) << j;
  }
  const State du1 = column(-1, d, 0), du2 = column(-1, 0, d);
  EXPECT_NEAR(du1[kV], gain[0], 1e-6 * std::abs(gain[0]));
  EXPECT_NEAR(du1[kAlphaDot], gain[1], 1e-6 * std::abs(gain[1]));
  EXPECT_NEAR(column(kBetaDot, 0, 0)[kBetaDot], -p.D * p.D * c / (2 * R * R) / yaw_inertia, 1e-6);
  EXPECT_NEAR(du2[kBetaDot], p.D / (2 * R * yaw_inertia), 1e-6);
}

}  // namespace
}  // namespace twbmr
