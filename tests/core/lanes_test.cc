// A run's rows and metrics are the same bits alone and among other runs in
// a vector, whatever its neighbours do (fall, stop, carry other gains).
#include "core/lanes.h"

#include <cstring>

#include <gtest/gtest.h>

#include "core/random.h"
#include "core/simulator.h"

namespace twbmr {
namespace {

Gains GoldenGains() { return {0.5, 1.5, 1.9, 0.05, 3.6, 0.3, 2.0, 3.4, 4.9, 1.0, 5.0, 0.44, 0.29}; }

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A robot with sensors, a filter, a lag, a limit and a disturbance, and
// variants as plant samples and candidates make them.
Scenario Robot() {
  Scenario sc;
  sc.name = "robot";
  sc.duration = 2;
  sc.initial[kAlpha] = 0.4;
  sc.initial[kX] = -0.2;
  sc.reference = Reference{ReferenceType::kLine, 0, 0, 0, 1.0, 1.0};
  sc.disturbance = Disturbance{Channel::kU1, 1.0, 40, 0};
  sc.controller.boundary_layer = 0.1;
  sc.controller.torque_limit = 50;
  sc.controller.lowpass[kAlphaDot] = 50;
  sc.sensors.present = true;
  sc.sensors.delay = 2;
  sc.sensors.noise.fill(0.003);
  sc.sensors.bias[kAlpha] = 0.005;
  sc.actuator.time_constant = 0.005;
  return sc;
}

std::vector<Scenario> Variants(int n) {
  std::vector<Scenario> runs;
  for (int i = 0; i < n; ++i) {
    Scenario sc = Robot();
    sc.plant.m_p = 27 + 2 * i;
    sc.plant.c = 0.7 + 0.05 * i;
    sc.sensors.seed = 11 + i;
    sc.actuator.time_constant = i % 3 == 2 ? 0.0 : 0.004 + 0.001 * i;  // an ideal motor among lagged ones
    sc.controller.boundary_layer = i % 2 ? 0.0 : 0.1 + 0.01 * i;       // sgn() beside a boundary layer
    sc.controller.lowpass[kV] = i % 2 ? 0.0 : 30;
    sc.controller.torque_limit = i == 1 ? std::optional<double>() : std::optional<double>(40 + i);
    // Motors of both drives beside none, friction beside none, encoders beside direct v and beta_dot.
    sc.actuator.motor = MotorModel{i % 4 != 2, 300.0 + i, i % 4 == 1 ? 400.0 : 80.0 + i, i % 4 == 1 ? MotorDrive::kVoltage : MotorDrive::kCurrent};
    sc.actuator.friction.coulomb = i % 2 ? 0.2 + 0.05 * i : 0.0;
    sc.sensors.encoder_counts = i % 3 == 0 ? 1024 * (i + 1) : 0;
    runs.push_back(sc);
  }
  // A lane that falls: far too little switching gain for a 1.2 rad tilt.
  runs.back().initial[kAlpha] = 1.2;
  return runs;
}

std::vector<LaneResult> Batch(const std::vector<Scenario>& runs, const std::vector<Gains>& gains, LaneSink* sink,
                              int stride) {
  std::vector<LaneRun> lanes;
  for (std::size_t i = 0; i < runs.size(); ++i) lanes.push_back({&runs[i], &gains[i]});
  const Bands bands;
  LaneBatchOptions o;
  o.bands = &bands;
  o.sink = sink;
  o.row_stride = stride;
  return RunBatch(PlantParams{}, lanes, o);
}

void ExpectSameSums(const MetricSums& a, const MetricSums& b, const std::string& where) {
  static_assert(sizeof(MetricSums) % sizeof(double) == 0);
  const double* x = reinterpret_cast<const double*>(&a);
  const double* y = reinterpret_cast<const double*>(&b);
  for (std::size_t i = 0; i < sizeof(MetricSums) / sizeof(double); ++i) EXPECT_TRUE(SameBits(x[i], y[i])) << where << " sum " << i;
}

// Every row of every lane, by lane.
class Recorder final : public LaneSink {
 public:
  explicit Recorder(std::size_t lanes) : rows(lanes) {}
  unsigned OnRow(const LaneRows& r, const LaneProgress&) override {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (r.active >> i & 1u) rows[i].push_back(SampleOf(r, static_cast<int>(i), true));
    }
    return 0;
  }
  std::vector<std::vector<Sample>> rows;
};

TEST(Lanes, EveryRunIsTheSameBitsAloneAndInAFullVector) {
  const int width = MachineLanes();
  const std::vector<Scenario> runs = Variants(width);
  std::vector<Gains> gains(runs.size(), GoldenGains());
  for (std::size_t i = 0; i < gains.size(); ++i) gains[i].k2 = 4.9 + 0.3 * static_cast<double>(i);  // candidates
  gains.back().k1 = 0.01;
  gains.back().k2 = 0.01;
  Recorder together(runs.size());
  const std::vector<LaneResult> all = Batch(runs, gains, &together, 1);
  int fell = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    Recorder alone(1);
    const LaneResult one = Batch({runs[i]}, {gains[i]}, &alone, 1).front();
    const std::string where = "lane " + std::to_string(i);
    EXPECT_EQ(one.summary.outcome, all[i].summary.outcome) << where;
    EXPECT_EQ(one.summary.rows, all[i].summary.rows) << where;
    ExpectSameSums(one.sums, all[i].sums, where);
    ASSERT_EQ(alone.rows[0].size(), together.rows[i].size()) << where;
    for (std::size_t k = 0; k < alone.rows[0].size(); ++k) {
      const Sample &a = alone.rows[0][k], &b = together.rows[i][k];
      for (int c = 0; c < kStateSize; ++c) {
        ASSERT_TRUE(SameBits(a.s[c], b.s[c])) << where << " row " << k;
        ASSERT_TRUE(SameBits(a.seen[c], b.seen[c])) << where << " row " << k;
      }
      ASSERT_TRUE(SameBits(a.control.u1, b.control.u1)) << where << " row " << k;
      ASSERT_TRUE(SameBits(a.control.u2, b.control.u2)) << where << " row " << k;
    }
    if (Failed(all[i].summary.outcome)) ++fell;
  }
  if (width > 1) {
    // The vector held a fallen run beside runs that completed.
    EXPECT_EQ(fell, 1);
    EXPECT_EQ(all.back().summary.outcome, Outcome::kFell);
    EXPECT_LT(all.back().summary.rows, all.front().summary.rows);
  }
}

// A lane that a sink stops (a pruned candidate) leaves the others unchanged.
TEST(Lanes, ALaneStoppedByTheSinkLeavesTheOthersAsTheyWere) {
  const int width = MachineLanes();
  if (width < 2) GTEST_SKIP() << "one lane on this machine";
  std::vector<Scenario> runs = Variants(width);
  runs.back().initial[kAlpha] = 0.3;
  const std::vector<Gains> gains(runs.size(), GoldenGains());
  class StopLaneZero final : public LaneSink {
   public:
    unsigned OnRow(const LaneRows& r, const LaneProgress& progress) override {
      // The sums so far: rows counted up to this one.
      EXPECT_EQ(progress.Sums(1).rows, r.k + 1);
      return r.k == 300 ? 1u : 0u;
    }
  } stop;
  const std::vector<LaneResult> stopped = Batch(runs, gains, &stop, 100);
  const std::vector<LaneResult> free = Batch(runs, gains, nullptr, 0);
  EXPECT_EQ(stopped[0].summary.outcome, Outcome::kStopped);
  EXPECT_EQ(stopped[0].summary.rows, 301);
  for (std::size_t i = 1; i < runs.size(); ++i) {
    EXPECT_EQ(stopped[i].summary.outcome, free[i].summary.outcome);
    ExpectSameSums(stopped[i].sums, free[i].sums, "lane " + std::to_string(i));
  }
}

// Batches are cut where the time line changes and at the lane count.
TEST(Lanes, BatchesFollowTheTimeLineAndTheLaneCount) {
  Scenario a = Robot(), b = Robot();
  b.duration = 3;
  const Gains g = GoldenGains();
  const std::vector<LaneRun> runs = {{&a, &g}, {&a, &g}, {&a, &g}, {&b, &g}, {&b, &g}};
  SetLanes(1);
  EXPECT_EQ(LaneBatches(runs).size(), 5u);
  SetLanes(MachineLanes());
  const auto batches = LaneBatches(runs);
  if (MachineLanes() >= 4) {
    ASSERT_EQ(batches.size(), 2u);
    EXPECT_EQ(batches[0], std::make_pair(std::size_t{0}, std::size_t{3}));
    EXPECT_EQ(batches[1], std::make_pair(std::size_t{3}, std::size_t{5}));
  }
  SetLanes(0);
  EXPECT_THROW(SetLanes(MachineLanes() + 1), std::invalid_argument);
}

// The sensors' noise of every lane is SplitMix64's normal stream of its seed
// (core/random.h), seven normals a sample in channel order.
TEST(Lanes, TheNoiseOfEveryLaneIsSplitMix64sStreamOfItsSeed) {
  std::vector<Scenario> runs(static_cast<std::size_t>(MachineLanes()), Robot());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].sensors.noise.fill(0.0);
    runs[i].sensors.noise[kAlpha] = 1.0;
    runs[i].sensors.bias.fill(0.0);
    runs[i].sensors.delay = 0;
    runs[i].sensors.seed = 1000 + 7 * i;
    runs[i].duration = 0.05;
  }
  const std::vector<Gains> gains(runs.size(), GoldenGains());
  Recorder rec(runs.size());
  Batch(runs, gains, &rec, 1);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SplitMix64 rng(runs[i].sensors.seed);
    for (const Sample& row : rec.rows[i]) {
      double normal = 0;
      for (int c = 0; c < kStateSize; ++c) {
        const double draw = rng.Normal();
        if (c == kAlpha) normal = draw;
      }
      EXPECT_NEAR(row.seen[kAlpha] - row.s[kAlpha], normal, 1e-12) << "lane " << i << " row " << row.k;
    }
  }
}

}  // namespace
}  // namespace twbmr
