#include "core/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/plant_model.h"
#include "core/random.h"

namespace twbmr {
namespace {

// Masses, lengths, the radius, the inertias and the motor's stall torque and
// no-load speed must be positive; the friction c, the wheel inertia K about
// a diameter, the actuator's lag and the gearbox's Coulomb friction must not
// be negative; a bias may be anything.
bool Possible(int param, double value) {
  if (!std::isfinite(value)) return false;
  if (param == kMotorStall || param == kMotorNoLoad) return value > 0;
  if (param == kActuatorTau || param == kFrictionCoulomb) return value >= 0;
  if (param >= kNumPlantParams) return true;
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

double Draw(const ParameterDistribution& d, double base, SplitMix64* rng) {
  switch (d.kind) {
    case ParameterDistribution::Kind::kNormal: return d.mean + d.std_dev * rng->Normal();
    case ParameterDistribution::Kind::kUniform: return d.lower + (d.upper - d.lower) * rng->Uniform();
    case ParameterDistribution::Kind::kRelative: return base * (1 + d.std_dev * rng->Normal());
  }
  return base;
}

// The drift, after every other draw so that a job without one keeps its samples.
void DrawDrift(const Drift& drift, SplitMix64* rng, PlantDraw* out) {
  for (const ParameterDistribution& d : drift.bias) out->bias_offset[static_cast<std::size_t>(d.param - kBiasAlpha)] = Draw(d, 0, rng);
  if (!drift.delay_offsets.empty()) {
    double u = rng->Uniform();
    std::size_t i = 0;
    while (i + 1 < drift.delay_offsets.size() && u >= drift.delay_probabilities[i]) u -= drift.delay_probabilities[i++];
    out->delay_offset = drift.delay_offsets[i];
  }
  const auto factor = [rng](double std_dev) {
    double f = 1;
    do {
      f = 1 + std_dev * rng->Normal();
    } while (f <= 0);
    return f;
  };
  if (drift.lag_std > 0) out->lag_factor = factor(drift.lag_std);
  if (drift.stall_std > 0) out->stall_factor = factor(drift.stall_std);
  if (drift.no_load_std > 0) out->no_load_factor = factor(drift.no_load_std);
  if (drift.friction_drawn) {
    out->coulomb = drift.friction_lower + (drift.friction_upper - drift.friction_lower) * rng->Uniform();
  }
}

std::vector<std::pair<int, double>> DrawOnce(const Uncertainty& u, const PlantParams& nominal, SplitMix64* rng) {
  std::vector<std::pair<int, double>> drawn;
  for (const IdentifiedDistribution& id : u.identified) {
    Eigen::VectorXd z(id.value.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = rng->Normal();
    const Eigen::VectorXd theta = id.value + id.scale * (id.cholesky * z);
    for (std::size_t i = 0; i < id.params.size(); ++i) drawn.emplace_back(id.params[i], theta[static_cast<Eigen::Index>(i)]);
  }
  for (const ParameterDistribution& d : u.parameters) drawn.emplace_back(d.param, Draw(d, PlantParamAt(nominal, d.param), rng));
  return drawn;
}

}  // namespace

PlantDraw DrawParameters(const Uncertainty& u, const PlantParams& nominal, int j, Stream stream) {
  SplitMix64 rng(PlantSeed(u.seed, stream, j));
  for (int attempt = 0; attempt <= kMaxRedraws; ++attempt) {
    PlantDraw draw;
    draw.values = DrawOnce(u, nominal, &rng);
    const bool possible =
        std::all_of(draw.values.begin(), draw.values.end(), [](const auto& d) { return Possible(d.first, d.second); });
    if (!possible || !Simulable(nominal, draw.values)) continue;
    DrawDrift(u.drift, &rng, &draw);
    return draw;
  }
  throw std::runtime_error("plant sample " + std::to_string(j) + " was impossible (a non-positive mass, " +
                           "length or inertia, a negative c, K or lag, or a plant whose equations of motion overflow) in " + std::to_string(kMaxRedraws + 1) +
                           " draws; narrow the distributions");
}

Scenario SampleScenario(const Scenario& sc, const PlantDraw& draw, int j, Stream stream) {
  Scenario s = sc;
  for (const auto& [param, value] : draw.values) {
    if (param < kNumPlantParams) {
      PlantParamAt(s.plant, param) = value;
    } else if (param == kActuatorTau) {
      s.actuator.time_constant = value;
    } else if (param == kMotorStall) {
      s.actuator.motor.stall_torque = value;
    } else if (param == kMotorNoLoad) {
      s.actuator.motor.no_load_speed = value;
    } else if (param == kFrictionCoulomb) {
      s.actuator.friction.coulomb = value;
    } else {
      s.sensors.bias[kBiasStateIndex[param - kBiasAlpha]] = value;
    }
  }
  for (int i = 0; i < kNumBiases; ++i) s.sensors.bias[kBiasStateIndex[i]] += draw.bias_offset[static_cast<std::size_t>(i)];
  s.sensors.delay = std::max(0, s.sensors.delay + draw.delay_offset);
  s.actuator.time_constant *= draw.lag_factor;
  s.actuator.motor.stall_torque *= draw.stall_factor;
  s.actuator.motor.no_load_speed *= draw.no_load_factor;
  if (draw.coulomb >= 0) s.actuator.friction.coulomb = draw.coulomb;
  s.sensors.seed = NoiseSeed(sc.sensors.seed, stream, j);
  return s;
}

std::vector<std::pair<int, double>> RealizedParameters(const Uncertainty& u, const PlantDraw& draw, const Scenario& sampled) {
  std::vector<std::pair<int, double>> out = draw.values;
  for (const ParameterDistribution& d : u.drift.bias) out.emplace_back(d.param, sampled.sensors.bias[kBiasStateIndex[d.param - kBiasAlpha]]);
  if (u.drift.lag_std > 0) out.emplace_back(kActuatorTau, sampled.actuator.time_constant);
  return out;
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
  for (const ParameterDistribution& d : u.drift.bias) add(d.param);
  if (u.drift.lag_std > 0) add(kActuatorTau);
  return list;
}

}  // namespace twbmr
