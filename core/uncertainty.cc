#include "core/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/plant_model.h"
#include "core/random.h"

namespace twbmr {
namespace {

// Masses, lengths, the radius and the inertias must be positive; the
// friction c, the wheel inertia K about a diameter and the actuator's lag
// must not be negative; a bias may be anything.
bool Possible(int param, double value) {
  if (!std::isfinite(value)) return false;
  if (param >= kNumPlantParams) return param != kActuatorTau || value >= 0;
  const std::string name = kPlantParamNames[param];
  if (name == "c" || name == "K") return value >= 0;
  if (name == "g") return true;
  return value > 0;
}

// A plant the simulator can run: its equations of motion give finite
// numbers upright and at a right angle (a value like 1e308 overflows them).
bool Simulable(const PlantParams& nominal, const std::vector<std::pair<int, double>>& drawn) {
  PlantParams p = nominal;
  for (const auto& [param, value] : drawn) {
    if (param < kNumPlantParams) PlantParamAt(p, param) = value;
  }
  for (const double alpha : {0.0, 1.5707963267948966}) {
    const AffineDynamics<double> a = AffineFromMechanics(p, ComputeMechanics(p, alpha, 1.0, 1.0, 1.0));
    for (const double x : {a.f1, a.g1, a.f2, a.g2, a.f3, a.g3}) {
      if (!std::isfinite(x)) return false;
    }
  }
  return true;
}

std::vector<std::pair<int, double>> DrawOnce(const Uncertainty& u, const PlantParams& nominal, SplitMix64* rng) {
  std::vector<std::pair<int, double>> drawn;
  for (const IdentifiedDistribution& id : u.identified) {
    Eigen::VectorXd z(id.value.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = rng->Normal();
    const Eigen::VectorXd theta = id.value + id.scale * (id.cholesky * z);
    for (std::size_t i = 0; i < id.params.size(); ++i) drawn.emplace_back(id.params[i], theta[static_cast<Eigen::Index>(i)]);
  }
  for (const ParameterDistribution& d : u.parameters) {
    double v = 0;
    switch (d.kind) {
      case ParameterDistribution::Kind::kNormal: v = d.mean + d.std_dev * rng->Normal(); break;
      case ParameterDistribution::Kind::kUniform: v = d.lower + (d.upper - d.lower) * rng->Uniform(); break;
      case ParameterDistribution::Kind::kRelative: v = PlantParamAt(nominal, d.param) * (1 + d.std_dev * rng->Normal()); break;
    }
    drawn.emplace_back(d.param, v);
  }
  return drawn;
}

}  // namespace

std::vector<std::pair<int, double>> DrawParameters(const Uncertainty& u, const PlantParams& nominal, int j) {
  SplitMix64 rng(u.seed + static_cast<std::uint64_t>(j));
  for (int attempt = 0; attempt <= kMaxRedraws; ++attempt) {
    std::vector<std::pair<int, double>> drawn = DrawOnce(u, nominal, &rng);
    const bool possible = std::all_of(drawn.begin(), drawn.end(), [](const auto& d) { return Possible(d.first, d.second); });
    if (possible && Simulable(nominal, drawn)) return drawn;
  }
  throw std::runtime_error("plant sample " + std::to_string(j) + " was impossible (a non-positive mass, " +
                           "length or inertia, a negative c, K or lag, or a plant whose equations of motion overflow) in " + std::to_string(kMaxRedraws + 1) +
                           " draws; narrow the distributions");
}

Scenario SampleScenario(const Scenario& sc, const std::vector<std::pair<int, double>>& drawn, int j) {
  Scenario s = sc;
  for (const auto& [param, value] : drawn) {
    if (param < kNumPlantParams) {
      PlantParamAt(s.plant, param) = value;
    } else if (param == kActuatorTau) {
      s.actuator.time_constant = value;
    } else {
      s.sensors.bias[kBiasStateIndex[param - kBiasAlpha]] = value;
    }
  }
  s.sensors.seed = sc.sensors.seed + static_cast<std::uint64_t>(j);
  return s;
}

std::vector<int> DrawnParameterList(const Uncertainty& u) {
  std::vector<int> list;
  const auto add = [&](int p) {
    if (std::find(list.begin(), list.end(), p) == list.end()) list.push_back(p);
  };
  for (const IdentifiedDistribution& id : u.identified) {
    for (int p : id.params) add(p);
  }
  for (const ParameterDistribution& d : u.parameters) add(d.param);
  return list;
}

}  // namespace twbmr
