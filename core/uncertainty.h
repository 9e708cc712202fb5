// The plants a gain set must serve beyond its nominal one (docs/model.md §11): a
// multivariate normal from an identification result, then independent
// distributions per parameter, then the drift of what a log cannot know
// (sensor biases, the delay, the motor's lag) around each scenario's own
// value, drawn sample by sample from SplitMix64.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "base/seeds.h"
#include "core/plant_params.h"
#include "core/robot_parameters.h"
#include "core/scenario.h"

namespace twbmr {

// theta = value + scale * L z, L the lower Cholesky factor of the covariance.
struct IdentifiedDistribution {
  std::string file;
  std::vector<int> params;  // robot parameter indices (core/robot_parameters.h), in the result's order
  Eigen::VectorXd value;
  Eigen::MatrixXd cholesky;  // of diag(std) correlation diag(std)
  double scale = 1;
};

struct ParameterDistribution {
  enum class Kind { kNormal, kUniform, kRelative };
  int param = 0;  // plant parameter index
  Kind kind = Kind::kNormal;
  double mean = 0, std_dev = 0;  // normal; relative uses std_dev
  double lower = 0, upper = 0;   // uniform
};

// What a log cannot know and a batch of robots does not share, drawn per
// sample as offsets from each scenario's own value (the job's, or the
// identified one with --identified): uncertainty.drift.
struct Drift {
  std::vector<ParameterDistribution> bias;  // param: a bias (kBiasAlpha ...); normal or uniform, added
  std::vector<int> delay_offsets;           // sensors.delay: whole samples added (the sum at least 0) ...
  std::vector<double> delay_probabilities;  // ... each with its probability (summing to 1)
  double lag_std = 0;                       // actuator.time_constant: times 1 + lag_std z, redrawn until positive
  // A batch of motors and a gearbox's temperature (docs/model.md §13):
  double stall_std = 0;       // actuator.motor.stall_torque: times 1 + stall_std z, redrawn until positive
  double no_load_std = 0;     // actuator.motor.no_load_speed: the same
  bool friction_drawn = false;       // actuator.friction.coulomb: uniform in [lower, upper], replacing the scenario's
  double friction_lower = 0, friction_upper = 0;

  bool Any() const {
    return !bias.empty() || !delay_offsets.empty() || lag_std > 0 || stall_std > 0 || no_load_std > 0 || friction_drawn;
  }
};

struct Uncertainty {
  int samples = 64;
  std::uint64_t seed = 1;
  std::vector<IdentifiedDistribution> identified;  // none or one
  std::vector<ParameterDistribution> parameters;   // in file order
  Drift drift;
};

// One sample's draw: the robot parameters it sets, and its drift.
struct PlantDraw {
  std::vector<std::pair<int, double>> values;  // (robot parameter, value), in the order drawn
  std::array<double, kNumBiases> bias_offset{};  // added to the scenario's bias, by kBiasAlpha + i
  int delay_offset = 0;                          // samples added to the scenario's delay
  double lag_factor = 1;                         // times the scenario's motor time constant
  double stall_factor = 1, no_load_factor = 1;   // times the scenario's motor's
  double coulomb = -1;                           // the gearbox friction drawn; < 0: the scenario's
};

// How many times a sample may be drawn again for an impossible plant.
inline constexpr int kMaxRedraws = 100;

// Plant samples one job or command may ask for (uncertainty.samples,
// robustness --samples): every sample is drawn and checked when the job is
// read, about a microsecond each.
inline constexpr int kMaxPlantSamples = 1000000;

// Plant sample j of a stream (base/seeds.h): the identified parameters,
// then `parameters` in order, then the drift. nominal gives the relative
// distributions their base. Throws std::runtime_error after kMaxRedraws
// impossible plants.
PlantDraw DrawParameters(const Uncertainty& u, const PlantParams& nominal, int j, Stream stream);

// Scenario sc run by sample j of a stream: the drawn parameters in its true
// plant (its sensors' biases, its actuator's lag), the drift added to its
// own bias, delay and lag, and its sensor noise from NoiseSeed.
Scenario SampleScenario(const Scenario& sc, const PlantDraw& draw, int j, Stream stream);

// What sample run sampled had: the draw's values, with the drifted biases
// and lag as the run had them (for tables that list a sample's parameters).
std::vector<std::pair<int, double>> RealizedParameters(const Uncertainty& u, const PlantDraw& draw, const Scenario& sampled);

// The parameters any draw sets or drifts, each once, in first-drawn order.
std::vector<int> DrawnParameterList(const Uncertainty& u);

}  // namespace twbmr
