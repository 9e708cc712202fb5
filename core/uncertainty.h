// The plants a gain set must serve beyond its nominal one (docs/model.md §11): a
// multivariate normal from an identification result, then independent
// distributions per parameter, drawn sample by sample from SplitMix64.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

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

struct Uncertainty {
  int samples = 64;
  std::uint64_t seed = 1;
  std::vector<IdentifiedDistribution> identified;  // none or one
  std::vector<ParameterDistribution> parameters;   // in file order
};

// How many times a sample may be drawn again for an impossible plant.
inline constexpr int kMaxRedraws = 100;

// Plant samples one job or command may ask for (uncertainty.samples,
// robustness --samples): every sample is drawn and checked when the job is
// read, about a microsecond each.
inline constexpr int kMaxPlantSamples = 1000000;

// The drawn parameters of plant sample j, as (index, value) pairs in the
// order they were drawn: the identified ones, then `parameters` in order.
// nominal gives the relative distributions their base. Throws
// std::runtime_error after kMaxRedraws impossible plants.
std::vector<std::pair<int, double>> DrawParameters(const Uncertainty& u, const PlantParams& nominal, int j);

// Scenario sc run by sample j: the drawn parameters in its true plant (its
// sensors' biases, its actuator's lag), its sensor noise seeded seed + j.
Scenario SampleScenario(const Scenario& sc, const std::vector<std::pair<int, double>>& drawn, int j);

// The parameters any draw sets, each once, in first-drawn order.
std::vector<int> DrawnParameterList(const Uncertainty& u);

}  // namespace twbmr
