#include "core/simulator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/plant_model.h"
#include "core/random.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

Scenario Tilted(double alpha) {
  Scenario sc;
  sc.name = "t";
  sc.duration = 3;
  sc.initial[kAlpha] = alpha;
  return sc;
}

Gains GoldenGains() {
  return {0.5, 1.5, 1.9, 0.05, 3.6, 0.3, 2.0, 3.4, 4.9, 1.0, 5.0, 0.44, 0.29};
}

TEST(Simulator, MirroredStartGivesTheMirroredTrajectory) {
  const PlantParams p;
  Scenario a;
  a.name = "a";
  a.duration = 3;
  a.initial << -0.4, 0.3, 0.5, 0.6, 0.1, 0.2, -0.3;
  a.reference = Reference{ReferenceType::kLine, 0.2, -0.1, 0.3, 0.8, 1.0};
  a.controller.boundary_layer = 0.05;
  Scenario b = a;
  b.initial[kY] = -a.initial[kY];
  b.initial[kBeta] = -a.initial[kBeta];
  b.initial[kBetaDot] = -a.initial[kBetaDot];
  b.reference.y0 = -a.reference.y0;
  b.reference.heading = -a.reference.heading;
  const auto ra = RecordRun(p, GoldenGains(), a);
  const auto rb = RecordRun(p, GoldenGains(), b);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 0; k < ra.size(); k += 10) {
    EXPECT_NEAR(rb[k].s[kX], ra[k].s[kX], 1e-9);
    EXPECT_NEAR(rb[k].s[kY], -ra[k].s[kY], 1e-9);
    EXPECT_NEAR(rb[k].s[kBeta], -ra[k].s[kBeta], 1e-9);
    EXPECT_NEAR(rb[k].s[kAlpha], ra[k].s[kAlpha], 1e-9);
    EXPECT_NEAR(rb[k].control.T_L, ra[k].control.T_R, 1e-7 * (1 + std::abs(ra[k].control.T_R)));
    EXPECT_NEAR(rb[k].control.T_R, ra[k].control.T_L, 1e-7 * (1 + std::abs(ra[k].control.T_L)));
  }
  EXPECT_GT(std::abs(ra.back().s[kY]), 1e-3);  // the case is not trivially symmetric
}

TEST(Simulator, RowCountIsDurationOverTsPlusOne) {
  Scenario sc = Tilted(0.3);
  sc.duration = 0.5;
  sc.controller.boundary_layer = 0.05;
  RunSummary s;
  EXPECT_EQ(RecordRun(PlantParams{}, GoldenGains(), sc, &s).size(), 501u);
  EXPECT_EQ(s.outcome, Outcome::kCompleted);
}

TEST(Simulator, UncontrolledRobotFallsAndTheLastRowIsTheFirstFallenState) {
  Scenario sc = Tilted(0.1);
  Gains zero{};  // denominator zero: singular on the first sample
  RunSummary s;
  RecordRun(PlantParams{}, zero, sc, &s);
  EXPECT_EQ(s.outcome, Outcome::kSingular);
  EXPECT_EQ(s.rows, 1);

  // Torque limit so small that the robot cannot be caught.
  sc.controller.torque_limit = 0.01;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc, &s);
  EXPECT_EQ(s.outcome, Outcome::kFell);
  EXPECT_GE(std::abs(rows.back().s[kAlpha]), M_PI / 2);
  EXPECT_LT(std::abs(rows[rows.size() - 2].s[kAlpha]), M_PI / 2);
}

// The limit holds each wheel within +-30 N m, and it acts: from 0.8 rad the
// unlimited controller asks more at the first sample, which the limited one
// commands as exactly the limit (the plant then receives the clamped sum).
TEST(Simulator, TorqueLimitClampsEachWheel) {
  Scenario sc = Tilted(0.8);
  sc.controller.boundary_layer = 0.05;
  const auto free = RecordRun(PlantParams{}, GoldenGains(), sc);
  sc.controller.torque_limit = 30;
  const auto limited = RecordRun(PlantParams{}, GoldenGains(), sc);
  ASSERT_GT(std::abs(free[0].control.T_L), 30.0) << "the test needs a start that asks for more than the limit";
  EXPECT_EQ(std::abs(limited[0].control.T_L), 30.0);
  int at_limit = 0;
  for (const Sample& r : limited) {
    ASSERT_LE(std::abs(r.control.T_L), 30.0);
    ASSERT_LE(std::abs(r.control.T_R), 30.0);
    at_limit += std::abs(r.control.T_L) == 30.0 || std::abs(r.control.T_R) == 30.0;
  }
  EXPECT_GT(at_limit, 0);
}

// d(t) = A sin(w t) adds to u1 (docs/model.md §4), which enters the plant
// through the input gains: over the first sample, from the same state and
// with the same command, alpha_dot changes by g1 A (1 - cos(w Ts)) / w and v
// by g2 times the same, to first order in Ts.
TEST(Simulator, ADisturbanceOnU1EntersThroughTheInputGains) {
  Scenario sc = Tilted(0.5);
  sc.controller.boundary_layer = 0.05;
  Scenario d = sc;
  const double A = 5.0, w = 40.0;
  d.disturbance = Disturbance{Channel::kU1, A, w, 0.0};
  const auto a = RecordRun(PlantParams{}, GoldenGains(), sc);
  const auto b = RecordRun(PlantParams{}, GoldenGains(), d);
  ASSERT_EQ(a[0].control.u1, b[0].control.u1);
  const AffineDynamics<double> g = ComputeAffineDynamics(PlantParams{}, a[0].s);
  const double impulse = A * (1 - std::cos(w * sc.controller.Ts)) / w;
  EXPECT_NEAR(b[1].s[kAlphaDot] - a[1].s[kAlphaDot], g.g1 * impulse, 0.02 * std::abs(g.g1 * impulse));
  EXPECT_NEAR(b[1].s[kV] - a[1].s[kV], g.g2 * impulse, 0.02 * std::abs(g.g2 * impulse));
  EXPECT_EQ(b[1].s[kBetaDot], a[1].s[kBetaDot]);  // u2 carries none of it
}

// docs/model.md §10 with no noise, no bias and no delay hands the controller the
// true state: the run is the ideal loop's, bit for bit.
TEST(Sensors, PerfectSensorsGiveTheIdealLoop) {
  Scenario ideal = Tilted(0.5);
  Scenario sensed = ideal;
  sensed.sensors.present = true;
  sensed.sensors.seed = 9;
  const auto a = RecordRun(PlantParams{}, GoldenGains(), ideal);
  const auto b = RecordRun(PlantParams{}, GoldenGains(), sensed);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].s, b[k].s) << k;
    ASSERT_EQ(a[k].control.u1, b[k].control.u1) << k;
  }
}

// A delay of d samples with no noise: the controller at sample k acts on the
// true state of sample k - d, and on that of sample 0 while k < d.
TEST(Sensors, ADelayedControllerActsOnTheStateOfDSamplesBefore) {
  Scenario sc = Tilted(0.5);
  sc.sensors.present = true;
  sc.sensors.delay = 3;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc);
  // Without noise or bias, what the sensors hand over is the true state of d samples before.
  for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(rows[k].seen, rows[k < 3 ? 0 : k - 3].s) << k;
  EXPECT_NE(rows[1].s, rows[0].s);  // the robot moved meanwhile
}

// A constant bias on alpha: the controller balances what it sees, but the
// robot can only stay put upright, so the true tilt goes to 0 (and the
// controller's reading to the bias). The rows record the truth.
TEST(Sensors, AnAlphaBiasLeavesTheRobotUprightAndTheRowsTrue) {
  Scenario sc = Tilted(0.3);
  sc.duration = 30;
  sc.sensors.present = true;
  sc.sensors.bias[kAlpha] = 0.01;
  RunSummary s;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc, &s);
  ASSERT_EQ(s.outcome, Outcome::kCompleted);
  EXPECT_NEAR(rows.back().s[kAlpha], 0.0, 1e-4);
  EXPECT_NEAR(rows.back().s[kX], 0.0, 1e-4);
  EXPECT_EQ(rows.front().s[kAlpha], 0.3);  // the true initial state, not the reading
}

// The noise is the documented stream (docs/model.md §10): SplitMix64 seeded
// with sensors.seed, seven Box-Muller normals a sample in the state's order,
// each times its channel's std. The scalar generator of core/random.h,
// written apart from the lanes' vector one, predicts every reading.
TEST(Sensors, TheNoiseIsTheSeedsSplitMix64StreamSevenNormalsASample) {
  Scenario sc = Tilted(0.5);
  sc.sensors.present = true;
  sc.sensors.noise[kAlpha] = 0.002;
  sc.sensors.noise[kBetaDot] = 0.01;
  sc.sensors.seed = 5;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc);
  SplitMix64 rng(5);
  for (std::size_t k = 0; k < 200; ++k) {
    double z[kStateSize];
    for (double& x : z) x = rng.Normal();
    EXPECT_NEAR(rows[k].seen[kAlpha] - rows[k].s[kAlpha], 0.002 * z[kAlpha], 1e-15) << k;
    EXPECT_NEAR(rows[k].seen[kBetaDot] - rows[k].s[kBetaDot], 0.01 * z[kBetaDot], 1e-14) << k;
    EXPECT_EQ(rows[k].seen[kX], rows[k].s[kX]) << k;
  }
}

}  // namespace
}  // namespace twbmr
