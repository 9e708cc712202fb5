// The motor on its battery, the gearbox's friction and the wheel encoders
// (docs/model.md §13), checked against what each one means in a run's rows.
#include <cmath>

#include <gtest/gtest.h>

#include "core/simulator.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

Gains GoldenGains() { return {0.5, 1.5, 1.9, 0.05, 3.6, 0.3, 2.0, 3.4, 4.9, 1.0, 5.0, 0.44, 0.29}; }

// Tracking a line at 1 m/s from a tilt: the wheels turn fast and the
// controller asks for large torques early.
Scenario Tracking() {
  Scenario sc;
  sc.name = "track";
  sc.duration = 3;
  sc.initial[kAlpha] = 0.3;
  sc.initial[kX] = -0.5;
  sc.reference = Reference{ReferenceType::kLine, 0, 0, 0, 1.0, 1.0};
  sc.controller.boundary_layer = 0.1;
  return sc;
}

std::pair<double, double> Speeds(const PlantParams& p, const State& s) {
  return WheelSpeeds(s[kV], s[kAlphaDot], s[kBetaDot], p.R, p.D);
}

// Without a lag each wheel is asked its commanded torque; a current loop
// gives it unless the battery's voltage cannot: |T - (-k omega)| > T_s.
TEST(Motor, ACurrentLoopGivesTheTorqueAskedUntilTheBatteryRunsOut) {
  Scenario sc = Tracking();
  sc.actuator.motor = MotorModel{true, 60, 20, MotorDrive::kCurrent};
  const double k = 60.0 / 20.0;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc);
  int short_rows = 0;
  for (const Sample& r : rows) {
    const auto [omega_L, omega_R] = Speeds(sc.plant, r.s);
    const double asked[2] = {r.control.T_L, r.control.T_R}, got[2] = {r.wheel_L, r.wheel_R};
    const double omega[2] = {omega_L, omega_R};
    bool short_here = false;
    for (int i = 0; i < 2; ++i) {
      const double high = 60 - k * omega[i], low = -60 - k * omega[i];
      const double expected = std::min(std::max(asked[i], low), high);
      ASSERT_NEAR(got[i], expected, 1e-12 * std::max(1.0, std::abs(expected))) << "row " << r.k;
      short_here = short_here || asked[i] > high || asked[i] < low;
    }
    short_rows += short_here;
  }
  ASSERT_GT(short_rows, 0) << "the test needs a motor that runs out of voltage";
  const RunMetrics m = EvaluateScenario(PlantParams{}, GoldenGains(), sc, Bands{});
  EXPECT_DOUBLE_EQ(m.voltage_limit, static_cast<double>(short_rows) / static_cast<double>(rows.size()));
  RunSummary summary;
  const auto again = RecordRun(PlantParams{}, GoldenGains(), sc, &summary);
  EXPECT_DOUBLE_EQ(MetricsOfRows(again, sc, summary).voltage_limit, m.voltage_limit);
  EXPECT_EQ(m.saturation, 0.0);
}

// A motor strong and fast enough never to run out changes a run only by
// the round-off of splitting u1, u2 into wheels and back.
TEST(Motor, AStrongEnoughMotorLeavesTheRunAsTheIdealActuator) {
  Scenario sc = Tracking();
  const auto ideal = RecordRun(PlantParams{}, GoldenGains(), sc);
  sc.actuator.motor = MotorModel{true, 1e6, 1e6, MotorDrive::kCurrent};
  const auto driven = RecordRun(PlantParams{}, GoldenGains(), sc);
  ASSERT_EQ(ideal.size(), driven.size());
  for (std::size_t k = 0; k < ideal.size(); ++k) {
    for (int c = 0; c < kStateSize; ++c) ASSERT_NEAR(driven[k].s[c], ideal[k].s[c], 1e-6) << "row " << k;
  }
  EXPECT_EQ(EvaluateScenario(PlantParams{}, GoldenGains(), sc, Bands{}).voltage_limit, 0.0);
}

// A plain duty gives T_s d - k omega: at speed the back-EMF takes torque away
// even where the duty is not clamped, so the robot lags behind the line.
TEST(Motor, AVoltageDriveLosesTorqueWithSpeed) {
  Scenario sc = Tracking();
  sc.actuator.motor = MotorModel{true, 200, 40, MotorDrive::kVoltage};
  const double k = 200.0 / 40.0;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc);
  for (const Sample& r : rows) {
    const auto [omega_L, omega_R] = Speeds(sc.plant, r.s);
    const double duty_L = std::min(std::max(r.control.T_L / 200, -1.0), 1.0);
    ASSERT_NEAR(r.wheel_L, 200 * duty_L - k * omega_L, 1e-9) << "row " << r.k;
    (void)omega_R;
  }
  Scenario ideal = Tracking();
  const RunMetrics with = EvaluateScenario(PlantParams{}, GoldenGains(), sc, Bands{});
  const RunMetrics without = EvaluateScenario(PlantParams{}, GoldenGains(), ideal, Bands{});
  EXPECT_GT(with.signal[kSigEx].iae, without.signal[kSigEx].iae);
}

// Coulomb friction takes F tanh(omega / w_s) from each wheel.
TEST(Friction, TakesItsTorqueFromEachWheel) {
  Scenario sc = Tracking();
  sc.actuator.friction = FrictionModel{1.5, 0.05};
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc);
  for (const Sample& r : rows) {
    const auto [omega_L, omega_R] = Speeds(sc.plant, r.s);
    ASSERT_NEAR(r.wheel_L, r.control.T_L - 1.5 * std::tanh(omega_L / 0.05), 1e-9) << "row " << r.k;
    ASSERT_NEAR(r.wheel_R, r.control.T_R - 1.5 * std::tanh(omega_R / 0.05), 1e-9) << "row " << r.k;
  }
}

// Encoders count whole steps of 2 pi / N; differenced over a sample, the
// speed they give is within one count per sample of the wheel's mean speed,
// so v seen is within R 2 pi / (N Ts) of the true v (plus its change over a
// sample and the pitch rate's noise, here none), and coarser encoders see it
// worse.
TEST(Encoders, GiveVWithinOneCountPerSample) {
  double worst[2] = {0, 0};
  const int counts[2] = {4096, 256};
  for (int e = 0; e < 2; ++e) {
    Scenario sc = Tracking();
    sc.sensors.present = true;
    sc.sensors.encoder_counts = counts[e];
    const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc);
    const double count_speed = sc.plant.R * 2 * M_PI / (counts[e] * sc.controller.Ts);
    for (std::size_t k = 2; k < rows.size(); ++k) {
      const double dv = std::abs(rows[k].s[kV] - rows[k - 1].s[kV]);
      const double err = std::abs(rows[k].seen[kV] - rows[k].s[kV]);
      ASSERT_LE(err, count_speed + dv + 1e-9) << counts[e] << " counts, row " << k;
      worst[e] = std::max(worst[e], err);
    }
  }
  EXPECT_GT(worst[1], 4 * worst[0]);
}

}  // namespace
}  // namespace twbmr
