#include "core/plant_model.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/disturbance.h"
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

TEST(Plant, AffineFormReproducesTheEquationsOfMotion) {
  PlantParams p;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int trial = 0; trial < 200; ++trial) {
    State s;
    for (int i = 0; i < kStateSize; ++i) s[i] = 2 * u(rng);
    s[kAlpha] = u(rng);
    const double u1 = 50 * u(rng), u2 = 20 * u(rng);
    const Mechanics<double> m = ComputeMechanics(p, s[kAlpha], s[kV], s[kAlphaDot], s[kBetaDot]);
    // Solve the three equations of SPEC §1 directly.
    Eigen::Matrix3d M;
    M << m.a11, m.a12, 0, m.a12, m.a22, 0, 0, 0, m.a33;
    const Eigen::Vector3d rhs(u1 / p.R - m.n1, -u1 - m.n2, p.D / (2 * p.R) * u2 - m.n3);
    const Eigen::Vector3d qdd = M.partialPivLu().solve(rhs);
    const State ds = StateDerivative(p, s, u1, u2);
    EXPECT_NEAR(ds[kV], qdd[0], 1e-9 * (1 + std::abs(qdd[0])));
    EXPECT_NEAR(ds[kAlphaDot], qdd[1], 1e-9 * (1 + std::abs(qdd[1])));
    EXPECT_NEAR(ds[kBetaDot], qdd[2], 1e-9 * (1 + std::abs(qdd[2])));
  }
}

TEST(Plant, LinearisationAtUprightHasThePapersPoles) {
  const PlantParams p;
  // (v, alpha, alpha_dot) subsystem, zero input, central differences.
  const auto f = [&](const Eigen::Vector3d& z) {
    State s = State::Zero();
    s[kV] = z[0];
    s[kAlpha] = z[1];
    s[kAlphaDot] = z[2];
    const State ds = StateDerivative(p, s, 0.0, 0.0);
    return Eigen::Vector3d(ds[kV], ds[kAlpha], ds[kAlphaDot]);
  };
  Eigen::Matrix3d A;
  const double d = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[j] = d;
    A.col(j) = (f(e) - f(-e)) / (2 * d);
  }
  Eigen::Vector3d ev = A.eigenvalues().real();
  std::sort(ev.data(), ev.data() + 3);
  EXPECT_NEAR(ev[0], -22.11, 0.01);
  EXPECT_NEAR(ev[1], -1.53, 0.01);
  EXPECT_NEAR(ev[2], 5.98, 0.01);
  EXPECT_NEAR(A.eigenvalues().imag().norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace twbmr
