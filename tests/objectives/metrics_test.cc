// The metrics of docs/model.md §7, each recomputed here from a run's recorded
// rows by its definition and compared with what the lanes accumulate while
// they run; and the metric table's names, units and transport.
#include "objectives/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "batch/run_codec.h"
#include "core/simulator.h"

namespace twbmr {
namespace {

Gains Start() { return {0.72, 3.3, 0.0125, 0.012, 3.4, 0.0157, 2.07, 11.8, 1.04, 1.28, 14.6, 0.138, 0.14}; }

// A line from (-1, -1) under a torque limit the start rides.
Scenario LimitedTrack() {
  Scenario sc;
  sc.name = "track";
  sc.duration = 4;
  sc.initial[kX] = -1;
  sc.initial[kY] = -1;
  sc.initial[kAlpha] = 0.3;
  sc.reference.type = ReferenceType::kLine;
  sc.reference.v = 1;
  sc.controller.torque_limit = 20;
  // A motor that runs out of voltage at speed (current drive, no lag: each
  // wheel is asked its commanded torque).
  sc.actuator.motor = MotorModel{true, 60, 25, MotorDrive::kCurrent};
  return sc;
}

// Every metric by its definition, from the rows alone.
std::map<std::string, double> ByDefinition(const std::vector<Sample>& rows, double T, double limit) {
  const Bands b;
  const double band[kNumSignals] = {b.position, b.position, b.angle, b.angle, b.speed};
  const auto z = [](const Sample& r, int i) {
    const double all[kNumSignals] = {r.control.e_x, r.control.e_y, r.control.e_beta, r.s[kAlpha], r.s[kV] - r.ref.V_d};
    return all[i];
  };
  const double Ts = rows[1].t - rows[0].t;
  std::map<std::string, double> m;
  double settle_all = 0;
  for (int i = 0; i < kNumSignals; ++i) {
    double iae = 0, ise = 0, itae = 0, settle = 0;
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {  // left rectangles
      const double a = std::abs(z(rows[k], i));
      iae += a * Ts;
      ise += a * a * Ts;
      itae += rows[k].t * a * Ts;
    }
    for (const Sample& r : rows) {
      if (std::abs(z(r, i)) > band[i]) settle = r.t;
    }
    const std::string n = kSignalNames[i];
    m["iae_" + n] = iae;
    m["ise_" + n] = ise;
    m["itae_" + n] = itae;
    m["settle_" + n] = settle;
    settle_all = std::max(settle_all, settle);
  }
  m["settle_all"] = settle_all;
  const double sign0 = rows.front().s[kAlpha] >= 0 ? 1 : -1;
  double over = 0, max_alpha = 0, effort = 0, peak = 0, c1 = 0, c2 = 0, l1 = 0, l2 = 0, lL = 0, lR = 0;
  int at_limit = 0, short_of_voltage = 0;
  const PlantParams p;
  const MotorModel motor = LimitedTrack().actuator.motor;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ControlOutput& c = rows[k].control;
    const State& s = rows[k].s;
    const double omega_L = (s[kV] - p.D / 2 * s[kBetaDot]) / p.R - s[kAlphaDot];
    const double omega_R = (s[kV] + p.D / 2 * s[kBetaDot]) / p.R - s[kAlphaDot];
    const double k_emf = motor.stall_torque / motor.no_load_speed;
    const auto beyond = [&](double T, double omega) {
      return T > motor.stall_torque - k_emf * omega || T < -motor.stall_torque - k_emf * omega;
    };
    if (beyond(c.T_L, omega_L) || beyond(c.T_R, omega_R)) ++short_of_voltage;
    over = std::max(over, -sign0 * rows[k].s[kAlpha]);
    max_alpha = std::max(max_alpha, std::abs(rows[k].s[kAlpha]));
    peak = std::max({peak, std::abs(c.T_L), std::abs(c.T_R)});
    if (std::abs(c.T_L) >= limit || std::abs(c.T_R) >= limit) ++at_limit;
    if (k == 0) continue;
    const ControlOutput& p = rows[k - 1].control;
    effort += (p.T_L * p.T_L + p.T_R * p.T_R) * Ts;
    c1 += std::abs(c.u1 - p.u1);
    c2 += std::abs(c.u2 - p.u2);
    if (rows[k - 1].t >= T / 2) {
      l1 += std::abs(c.u1 - p.u1);
      l2 += std::abs(c.u2 - p.u2);
      lL += std::abs(c.T_L - p.T_L);
      lR += std::abs(c.T_R - p.T_R);
    }
  }
  m["overshoot_alpha"] = over;
  m["max_abs_alpha"] = max_alpha;
  m["effort"] = effort;
  m["peak_torque"] = peak;
  m["chatter_u1"] = c1 / T;
  m["chatter_u2"] = c2 / T;
  m["t_end"] = rows.back().t;
  m["chatter_u1_late"] = l1 / (T / 2);
  m["chatter_u2_late"] = l2 / (T / 2);
  m["chatter_TL_late"] = lL / (T / 2);
  m["chatter_TR_late"] = lR / (T / 2);
  m["saturation"] = static_cast<double>(at_limit) / static_cast<double>(rows.size());
  m["voltage_limit"] = static_cast<double>(short_of_voltage) / static_cast<double>(rows.size());
  return m;
}

TEST(Metrics, EveryMetricIsItsDefinitionOverTheRecordedRows) {
  const Scenario sc = LimitedTrack();
  RunSummary summary;
  const std::vector<Sample> rows = RecordRun(PlantParams{}, Start(), sc, &summary);
  ASSERT_FALSE(Failed(summary.outcome));
  const std::map<std::string, double> expected = ByDefinition(rows, sc.duration, *sc.controller.torque_limit);
  ASSERT_GT(expected.at("voltage_limit"), 0.0) << "the test needs a motor that runs out of voltage";
  ASSERT_GT(expected.at("saturation"), 0.0) << "the test needs a start that rides the limit";
  const RunMetrics lanes = EvaluateScenario(PlantParams{}, Start(), sc);
  const std::vector<std::string> names = MetricNames();
  ASSERT_EQ(names.size(), expected.size()) << "a metric without its definition here, or a definition without its metric";
  for (const std::string& name : names) {
    ASSERT_EQ(expected.count(name), 1u) << name;
    const double want = expected.at(name);
    EXPECT_NEAR(MetricByName(lanes, name), want, 1e-9 * std::max(1.0, std::abs(want))) << name;
  }
  EXPECT_GT(lanes.saturation, 0) << "the line's start rides the limit";
  EXPECT_GT(lanes.settle_all, 0);
}

TEST(Metrics, NamesAreUniqueAndEachHasItsUnit) {
  const std::vector<std::string> names = MetricNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kNumSignalMetrics * kNumSignals + kNumRunMetrics));
  EXPECT_EQ(MetricUnit("iae_e_x"), "m s");
  EXPECT_EQ(MetricUnit("ise_alpha"), "rad^2 s");
  EXPECT_EQ(MetricUnit("itae_v"), "m/s s^2");
  EXPECT_EQ(MetricUnit("settle_e_beta"), "s");
  EXPECT_EQ(MetricUnit("chatter_u1_late"), "N m/s");
  EXPECT_EQ(MetricUnit("saturation"), "");
  EXPECT_FALSE(IsMetricName("chatter"));
  EXPECT_TRUE(std::isnan(MetricByName(RunMetrics{}, "chatter")));
}

TEST(Metrics, EveryMetricCrossesTheCodecInItsOwnSlot) {
  RunMetrics m;
  m.outcome = Outcome::kFell;
  m.duration = 4;
  const std::vector<std::string> names = MetricNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    // Each metric gets a value no other has, through the public names.
    const double value = 1.5 + static_cast<double>(i);
    int written = 0;
    ForEachMetric(m, [&](double& v) {
      if (written++ == static_cast<int>(i)) v = value;
    });
    ASSERT_EQ(MetricByName(m, names[i]), value) << names[i] << ": ForEachMetric's order is not the names' order";
  }
  std::vector<double> wire(kMetricsWidth + 1, -7.0);
  EncodeMetrics(m, wire.data());
  EXPECT_EQ(wire.back(), -7.0) << "the encoding is wider than kMetricsWidth";
  const RunMetrics back = DecodeMetrics(wire.data());
  EXPECT_EQ(back.outcome, Outcome::kFell);
  EXPECT_EQ(back.duration, 4);
  for (const std::string& name : names) EXPECT_EQ(MetricByName(back, name), MetricByName(m, name)) << name;
}

}  // namespace
}  // namespace twbmr
