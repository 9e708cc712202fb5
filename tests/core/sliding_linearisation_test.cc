// The third-order linearisation of the balancing loop on its sliding manifold
// (core/sliding_linearisation.h) against the nonlinear sampled closed loop.
#include "core/sliding_linearisation.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/simulator.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

// (s + 2)(s + 2.5)(s + 3)
constexpr BalancingPolynomial kPoles{7.5, 18.5, 15.0};

Gains LinearDesign(const PlantParams& p) {
  Gains g;
  g.kbeta = 1;
  g.c5 = 2;
  g.k4 = 5;
  g.zeta = 1;
  g.k1 = 0;    // no switching: the linear part alone
  g.k2 = 300;  // fast reaching (k2 Ts = 0.3: well inside the sampled law's stability)
  return PlaceBalancingPoles(p, g, kPoles);
}

TEST(SlidingLinearisation, PlacedPolesGiveBackTheirPolynomial) {
  const PlantParams p;
  const BalancingPolynomial c = BalancingPolynomialOf(p, LinearDesign(p));
  EXPECT_NEAR(c.a2, kPoles.a2, 1e-12);
  EXPECT_NEAR(c.a1, kPoles.a1, 1e-12);
  EXPECT_NEAR(c.a0, kPoles.a0, 1e-12);
}

TEST(SlidingLinearisation, PredictsTheSmallSignalBalancingResponse) {
  // From a small tilt, once S has reached 0, alpha follows the linear model.
  const PlantParams p;
  const Gains g = LinearDesign(p);
  Scenario sc;
  sc.duration = 3;
  sc.initial[kAlpha] = 0.01;
  sc.plant = p;
  sc.controller.type = ControllerType::kHsmc;  // c2 = c4 = 0
  std::vector<Sample> rows;
  Simulate(p, g, sc, [&](const Sample& r) {
    rows.push_back(r);
    return true;
  });
  ASSERT_EQ(rows.size(), 3001u);

  // The linear model in (x, v, alpha), started from the simulated state at
  // 0.05 s, when the reaching phase is over.
  double A = 0, B = 0;
  TorqueFreeInertias(p, &A, &B);
  const double rho = g.gamma / g.zeta, D = A - B * rho, mgL = p.m_p * p.g * p.L;
  Eigen::Matrix3d M;
  M << 0, 1, 0,                                                  //
      -B * g.c3 * rho * g.kx / D, B * rho * (g.kx - g.c3) / D, (mgL - B * g.c3 * g.c3) / D,  //
      -rho * g.kx, -rho, -g.c3;
  // Its characteristic polynomial is the placed one.
  const Eigen::Vector3cd eig = M.eigenvalues();
  std::vector<double> re;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(eig[i].imag(), 0, 1e-6);
    re.push_back(eig[i].real());
  }
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -3, 1e-6);
  EXPECT_NEAR(re[1], -2.5, 1e-6);
  EXPECT_NEAR(re[2], -2, 1e-6);

  const int k0 = 50;
  Eigen::Vector3d z(rows[k0].s[kX], rows[k0].s[kV], rows[k0].s[kAlpha]);
  const double h = 1e-3;
  double worst = 0;
  for (std::size_t k = k0; k + 1 < rows.size(); ++k) {
    worst = std::max(worst, std::abs(z[2] - rows[k].s[kAlpha]));
    const Eigen::Vector3d k1 = M * z, k2 = M * (z + 0.5 * h * k1), k3 = M * (z + 0.5 * h * k2), k4 = M * (z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT(worst, 0.02 * 0.01) << "alpha differs from the linear model by " << worst << " rad";
}

// The fastest linear design with overshoot <= 0.4 x the tilt from a small tilt
// (twbmr poles --tilts): poles -3, -5, -5. reports/paper/README.md, "What the tuned paper set
// reaches": it meets 1.8 s linearly, overshoots more and more from larger
// tilts, and falls from 1 rad, where its rho exceeds the singular A/B.
constexpr BalancingPolynomial kSmallTiltOptimum{13, 55, 75};  // (s + 3)(s + 5)^2

RunMetrics FromTilt(const PlantParams& p, const Gains& g, double tilt) {
  Scenario sc;
  sc.duration = 10;
  sc.initial[kAlpha] = tilt;
  sc.plant = p;
  Bands bands;  // scaled with the tilt, as twbmr poles --tilts does
  bands.position *= tilt;
  bands.speed *= tilt;
  bands.angle *= tilt;
  return EvaluateScenario(p, g, sc, bands);
}

TEST(SlidingLinearisation, TheSmallTiltOptimumDegradesWithTheTiltAndFallsFromOneRadian) {
  const PlantParams p;
  Gains g = LinearDesign(p);
  g.zeta = 0.08;
  g = PlaceBalancingPoles(p, g, kSmallTiltOptimum);
  const double rho = g.gamma / g.zeta;
  EXPECT_GT(rho, SingularRho(p, 1.0)) << "the law's denominator changes sign before 1 rad";
  EXPECT_LT(rho, SingularRho(p, 0.0));
  EXPECT_NEAR(SingularRho(p, 0.0), 2.10, 0.01);
  EXPECT_NEAR(SingularRho(p, 1.0), 1.56, 0.01);

  const RunMetrics small = FromTilt(p, g, 0.01);
  ASSERT_FALSE(Failed(small.outcome));
  EXPECT_NEAR(small.overshoot_alpha / 0.01, 0.4, 0.03);
  EXPECT_LT(small.settle_all, 2.0);  // the linear model's limit: well inside the paper's 3 s

  const RunMetrics half = FromTilt(p, g, 0.5);
  ASSERT_FALSE(Failed(half.outcome));
  EXPECT_GT(half.overshoot_alpha / 0.5, 0.6) << "the nonlinearity nearly doubles the relative overshoot";

  EXPECT_TRUE(Failed(FromTilt(p, g, 1.0).outcome));
}

}  // namespace
}  // namespace twbmr
