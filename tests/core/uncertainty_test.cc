// Plant samples of docs/model.md §11 against a sampler written here from the model's
// words, and against the moments of the distribution they draw from.
#include "core/uncertainty.h"

#include <cmath>
#include <cstdint>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace twbmr {
namespace {

// docs/model.md §10's stream, written out again: SplitMix64, 53-bit uniforms, one
// Box-Muller normal per pair of uniforms.
struct SpecStream {
  std::uint64_t state;
  std::uint64_t Next() {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(Next() >> 11) * std::ldexp(1.0, -53); }
  double Normal() {
    const double u1 = 1 - Uniform(), u2 = Uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
};

// m_p and c identified with correlation -0.6, then I_A uniform and I_C relative.
Uncertainty Example() {
  Uncertainty u;
  u.seed = 7;
  IdentifiedDistribution id;
  id.params = {PlantParamIndex("m_p"), PlantParamIndex("c")};
  id.value = Eigen::Vector2d(30, 0.9);
  Eigen::Matrix2d cov;
  const double s_m = 0.5, s_c = 0.05, rho = -0.6;
  cov << s_m * s_m, rho * s_m * s_c, rho * s_m * s_c, s_c * s_c;
  id.cholesky = Eigen::LLT<Eigen::Matrix2d>(cov).matrixL();
  id.scale = 2;
  u.identified.push_back(id);
  ParameterDistribution ia;
  ia.param = PlantParamIndex("I_A");
  ia.kind = ParameterDistribution::Kind::kUniform;
  ia.lower = 0.004;
  ia.upper = 0.006;
  ParameterDistribution ic;
  ic.param = PlantParamIndex("I_C");
  ic.kind = ParameterDistribution::Kind::kRelative;
  ic.std_dev = 0.2;
  u.parameters = {ia, ic};
  return u;
}

TEST(Uncertainty, SampleJIsTheSpecsStreamSeededSeedPlusJ) {
  const Uncertainty u = Example();
  PlantParams nominal;
  nominal.I_C = 0.003;
  const double s_m = 0.5, s_c = 0.05, rho = -0.6;
  for (int j : {0, 1, 17, 999}) {
    SpecStream rng{u.seed + static_cast<std::uint64_t>(j)};
    const double z1 = rng.Normal(), z2 = rng.Normal();
    // L of [[s_m^2, rho s_m s_c], [., s_c^2]] by hand.
    const double m_p = 30 + 2 * (s_m * z1);
    const double c = 0.9 + 2 * (rho * s_c * z1 + s_c * std::sqrt(1 - rho * rho) * z2);
    const double I_A = 0.004 + 0.002 * rng.Uniform();
    const double I_C = 0.003 * (1 + 0.2 * rng.Normal());
    const auto drawn = DrawParameters(u, nominal, j, Stream::kTuning).values;
    ASSERT_EQ(drawn.size(), 4u);
    EXPECT_NEAR(drawn[0].second, m_p, 1e-12 * m_p) << j;
    EXPECT_NEAR(drawn[1].second, c, 1e-12) << j;
    EXPECT_DOUBLE_EQ(drawn[2].second, I_A) << j;
    EXPECT_DOUBLE_EQ(drawn[3].second, I_C) << j;
  }
}

TEST(Uncertainty, TenThousandDrawsReproduceTheIdentifiedMeanAndCovariance) {
  const Uncertainty u = Example();
  const int n = 10000;
  Eigen::MatrixXd x(n, 2);
  for (int j = 0; j < n; ++j) {
    const auto drawn = DrawParameters(u, PlantParams{}, j, Stream::kTuning).values;
    x(j, 0) = drawn[0].second;
    x(j, 1) = drawn[1].second;
  }
  const Eigen::RowVector2d mean = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - mean;
  const Eigen::Matrix2d cov = centred.transpose() * centred / (n - 1);
  // scale 2: the covariance is 4 times the identified one.
  const double s_m = 2 * 0.5, s_c = 2 * 0.05;
  EXPECT_NEAR(mean[0], 30, 4 * s_m / std::sqrt(n));
  EXPECT_NEAR(mean[1], 0.9, 4 * s_c / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(cov(0, 0)), s_m, 4 * s_m / std::sqrt(2.0 * n));
  EXPECT_NEAR(std::sqrt(cov(1, 1)), s_c, 4 * s_c / std::sqrt(2.0 * n));
  EXPECT_NEAR(cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1)), -0.6, 4 * (1 - 0.36) / std::sqrt(n));
}

TEST(Uncertainty, AnImpossiblePlantIsDrawnAgainFromTheSameStream) {
  Uncertainty u;
  ParameterDistribution c;
  c.param = PlantParamIndex("c");
  c.mean = 0.1;
  c.std_dev = 0.1;  // negative about 16 % of the time
  u.parameters = {c};
  for (int j = 0; j < 200; ++j) {
    SpecStream rng{u.seed + static_cast<std::uint64_t>(j)};
    double v = 0.1 + 0.1 * rng.Normal();
    while (v < 0) v = 0.1 + 0.1 * rng.Normal();
    EXPECT_EQ(DrawParameters(u, PlantParams{}, j, Stream::kTuning).values[0].second, v) << j;
  }
  u.parameters[0].mean = -10;  // never possible
  EXPECT_THROW(DrawParameters(u, PlantParams{}, 0, Stream::kTuning), std::runtime_error);
}

TEST(Uncertainty, ASampleScenarioKeepsWhatIsNotDrawnAndShiftsTheNoiseSeed) {
  Scenario sc;
  sc.plant.m_p = 33;
  sc.plant.c = 0.8;
  sc.sensors.present = true;
  sc.sensors.seed = 5;
  PlantDraw draw;
  draw.values = {{PlantParamIndex("c"), 1.2}};
  const Scenario s = SampleScenario(sc, draw, 3, Stream::kTuning);
  EXPECT_EQ(s.plant.c, 1.2);
  EXPECT_EQ(s.plant.m_p, 33);
  EXPECT_EQ(s.sensors.seed, 8u);
}

// The drift moves the scenario's own values: a bias offset adds, a delay
// offset adds but never below 0 samples, a lag factor multiplies.
TEST(Uncertainty, TheDriftMovesTheScenariosOwnBiasDelayAndLag) {
  Scenario sc;
  sc.sensors.present = true;
  sc.sensors.bias[kAlpha] = -0.005;
  sc.sensors.delay = 1;
  sc.actuator.time_constant = 0.004;
  PlantDraw draw;
  draw.bias_offset[0] = 0.012;  // kBiasAlpha
  draw.delay_offset = -2;
  draw.lag_factor = 1.5;
  const Scenario s = SampleScenario(sc, draw, 0, Stream::kTuning);
  EXPECT_DOUBLE_EQ(s.sensors.bias[kAlpha], 0.007);
  EXPECT_EQ(s.sensors.delay, 0);
  EXPECT_DOUBLE_EQ(s.actuator.time_constant, 0.006);
}

// A batch of motors and a gearbox's friction (docs/model.md §13): the
// factors have mean 1 and the asked std, the friction is uniform in its
// range, and drawing them leaves the draws before them as they were.
TEST(Uncertainty, MotorsAndFrictionDriftAfterTheOtherDraws) {
  Uncertainty u;
  u.seed = 9;
  u.drift.lag_std = 0.3;
  const PlantParams nominal;
  std::vector<double> lag_before;
  for (int j = 0; j < 2000; ++j) lag_before.push_back(DrawParameters(u, nominal, j, Stream::kTuning).lag_factor);
  u.drift.stall_std = 0.05;
  u.drift.no_load_std = 0.1;
  u.drift.friction_drawn = true;
  u.drift.friction_lower = 0.2;
  u.drift.friction_upper = 1.0;
  double stall = 0, stall2 = 0, speed = 0, friction = 0, lowest = 1e9, highest = -1e9;
  const int n = 2000;
  for (int j = 0; j < n; ++j) {
    const PlantDraw d = DrawParameters(u, nominal, j, Stream::kTuning);
    ASSERT_EQ(d.lag_factor, lag_before[static_cast<std::size_t>(j)]) << "sample " << j;
    stall += d.stall_factor;
    stall2 += d.stall_factor * d.stall_factor;
    speed += d.no_load_factor;
    friction += d.coulomb;
    lowest = std::min(lowest, d.coulomb);
    highest = std::max(highest, d.coulomb);
  }
  stall /= n;
  EXPECT_NEAR(stall, 1.0, 4 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(stall2 / n - stall * stall), 0.05, 0.005);
  EXPECT_NEAR(speed / n, 1.0, 4 * 0.1 / std::sqrt(n));
  // Uniform on [0.2, 1]: mean 0.6, std 0.8 / sqrt(12).
  EXPECT_NEAR(friction / n, 0.6, 4 * 0.8 / std::sqrt(12.0 * n));
  EXPECT_GE(lowest, 0.2);
  EXPECT_LE(highest, 1.0);
  // Applied to a scenario's motor and gearbox.
  Scenario sc;
  sc.actuator.motor = MotorModel{true, 60, 25, MotorDrive::kCurrent};
  PlantDraw draw;
  draw.stall_factor = 0.9;
  draw.no_load_factor = 1.1;
  draw.coulomb = 0.7;
  const Scenario s = SampleScenario(sc, draw, 0, Stream::kTuning);
  EXPECT_DOUBLE_EQ(s.actuator.motor.stall_torque, 54);
  EXPECT_DOUBLE_EQ(s.actuator.motor.no_load_speed, 27.5);
  EXPECT_DOUBLE_EQ(s.actuator.friction.coulomb, 0.7);
}

}  // namespace
}  // namespace twbmr
