#include "io/uncertainty_reader.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <cmath>
#include <fmt/format.h>

#include "base/interrupt.h"
#include "io/identification_file.h"
#include "objectives/identify_spec.h"

namespace twbmr {
namespace {

std::string RelativeToJob(const std::string& job_file, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_relative() ? (std::filesystem::path(job_file).parent_path() / p).string() : path;
}

int ParameterIndex(MapReader& r, const std::string& key) {
  const int i = PlantParamIndex(key);
  if (i < 0) r.Fail(key, "unknown plant parameter (D L R m_p m_w J K I_A I_B I_C g c)");
  return i;
}

// normal, uniform or (where relative is allowed) relative.
ParameterDistribution ReadDistribution(MapReader r, int param, bool relative_allowed = true) {
  ParameterDistribution d;
  d.param = param;
  const std::vector<std::string> keys = r.Keys();
  if (keys.size() != 1) {
    r.Fail(keys.empty() ? "normal" : keys.back(),
           relative_allowed ? "give exactly one of normal, uniform or relative" : "give exactly one of normal or uniform");
  }
  if (r.Has("normal")) {
    MapReader n = r.Map("normal");
    if (!n.Read("mean", &d.mean)) n.FailMissing("mean");
    if (!n.Read("std", &d.std_dev)) n.FailMissing("std");
    RequirePositive(n, "std", d.std_dev);
    n.Finish();
  } else if (r.Has("uniform")) {
    d.kind = ParameterDistribution::Kind::kUniform;
    MapReader n = r.Map("uniform");
    if (!n.Read("lower", &d.lower)) n.FailMissing("lower");
    if (!n.Read("upper", &d.upper)) n.FailMissing("upper");
    if (!(d.upper > d.lower)) n.Fail("upper", fmt::format("must be above lower ({}), got {}", d.lower, d.upper));
    n.Finish();
  } else if (relative_allowed && r.Has("relative")) {
    d.kind = ParameterDistribution::Kind::kRelative;
    MapReader n = r.Map("relative");
    if (!n.Read("std", &d.std_dev)) n.FailMissing("std");
    RequirePositive(n, "std", d.std_dev);
    n.Finish();
  }
  r.Finish();
  return d;
}

// One list of numbers, as long as the YAML list at key (at least one).
std::vector<double> ReadList(MapReader& r, const std::string& key) {
  if (!r.Has(key)) r.FailMissing(key);
  const YAML::Node list = r.Node(key);
  return ReadNumberList(r, key, list.IsSequence() && list.size() > 0 ? list.size() : 1);
}

// sensors.delay: {offsets: [-1, 0, 1], probabilities: [0.25, 0.5, 0.25]}.
void ReadDelayDrift(MapReader r, Drift* drift) {
  const std::vector<double> offsets = ReadList(r, "offsets");
  const std::vector<double> p = ReadList(r, "probabilities");
  if (p.size() != offsets.size()) {
    r.Fail("probabilities", fmt::format("expected one per offset ({}), got {}", offsets.size(), p.size()));
  }
  double sum = 0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (offsets[i] != std::round(offsets[i]) || std::abs(offsets[i]) > 1000) {
      r.Fail("offsets", fmt::format("expected whole samples (at most 1000 either way), got {}", offsets[i]));
    }
    if (!(p[i] > 0)) r.Fail("probabilities", fmt::format("each must be positive, got {}", p[i]));
    drift->delay_offsets.push_back(static_cast<int>(offsets[i]));
    sum += p[i];
  }
  if (std::abs(sum - 1) > 1e-9) r.Fail("probabilities", fmt::format("must sum to 1, got {}", sum));
  drift->delay_probabilities = p;
  r.Finish();
}

// {relative: {std}}: a factor 1 + std z.
double ReadRelativeStd(MapReader d) {
  MapReader rel = d.Map("relative");
  double std_dev = 0;
  if (!rel.Read("std", &std_dev)) rel.FailMissing("std");
  RequirePositive(rel, "std", std_dev);
  rel.Finish();
  d.Finish();
  return std_dev;
}

// uncertainty.drift: what a log cannot know, as offsets from each
// scenario's own value (docs/model.md §11).
Drift ReadDrift(MapReader r) {
  Drift drift;
  for (const std::string& name : r.Keys()) {
    const int param = RobotParamIndex(name);
    if (name == "sensors.delay") {
      ReadDelayDrift(r.Map(name), &drift);
    } else if (name == "actuator.time_constant") {
      drift.lag_std = ReadRelativeStd(r.Map(name));
    } else if (name == "actuator.motor.stall_torque") {
      drift.stall_std = ReadRelativeStd(r.Map(name));
    } else if (name == "actuator.motor.no_load_speed") {
      drift.no_load_std = ReadRelativeStd(r.Map(name));
    } else if (name == "actuator.friction.coulomb") {
      MapReader d = r.Map(name);
      MapReader u = d.Map("uniform");
      if (!u.Read("lower", &drift.friction_lower)) u.FailMissing("lower");
      if (!u.Read("upper", &drift.friction_upper)) u.FailMissing("upper");
      RequireNonNegative(u, "lower", drift.friction_lower);
      if (!(drift.friction_upper >= drift.friction_lower)) {
        u.Fail("upper", fmt::format("must be at least lower ({}), got {}", drift.friction_lower, drift.friction_upper));
      }
      drift.friction_drawn = true;
      u.Finish();
      d.Finish();
    } else if (param >= kBiasAlpha && param < kActuatorTau) {
      drift.bias.push_back(ReadDistribution(r.Map(name), param, false));
    } else {
      r.Fail(name, "drifts are sensors.bias.<alpha|v|alpha_dot|beta_dot>, sensors.delay, actuator.time_constant, "
                   "actuator.motor.stall_torque, actuator.motor.no_load_speed and actuator.friction.coulomb");
    }
  }
  r.Finish();
  return drift;
}

}  // namespace

void CheckDraws(const Uncertainty& u, const PlantParams& nominal, int n, Stream stream, const std::string& where) {
  for (int j = 0; j < n; ++j) {
    if (j % 1024 == 0) ThrowIfInterrupted();  // a million draws take about a second
    try {
      DrawParameters(u, nominal, j, stream);
    } catch (const std::runtime_error& e) {
      throw InputError(where + ": " + e.what());
    }
  }
}

Uncertainty ReadUncertainty(MapReader r, const PlantParams& nominal, const std::string& job_file,
                            const std::string& identified_override, std::vector<std::string>* warnings) {
  Uncertainty u;
  if (r.Read("samples", &u.samples) && (u.samples < 1 || u.samples > kMaxPlantSamples)) {
    r.Fail("samples", fmt::format("must be from 1 to {}, got {}", kMaxPlantSamples, u.samples));
  }
  r.Read("seed", &u.seed);
  double scale = 1;
  std::string file;
  if (r.Has("identified")) {
    MapReader id = r.Map("identified");
    if (!id.Read("file", &file)) id.FailMissing("file");
    if (id.Read("scale", &scale)) RequirePositive(id, "scale", scale);
    id.Finish();
    file = RelativeToJob(job_file, file);
  }
  if (!identified_override.empty()) file = identified_override;
  if (!file.empty()) u.identified.push_back(ReadIdentifiedDistribution(file, scale));
  if (r.Has("parameters")) {
    MapReader p = r.Map("parameters");
    for (const std::string& name : p.Keys()) {
      u.parameters.push_back(ReadDistribution(p.Map(name), ParameterIndex(p, name)));
      for (const IdentifiedDistribution& id : u.identified) {
        if (std::find(id.params.begin(), id.params.end(), u.parameters.back().param) == id.params.end()) continue;
        warnings->push_back(fmt::format("{}: overrides the {} that {} identified: the job's distribution is drawn after "
                                        "the identified one and wins",
                                        p.Locate(name), name, id.file));
      }
    }
    p.Finish();
  }
  if (r.Has("drift")) u.drift = ReadDrift(r.Map("drift"));
  CheckDraws(u, nominal, u.samples, Stream::kTuning, Where(r.file(), r.node()) + ": " + r.path());
  r.Finish();
  return u;
}

}  // namespace twbmr
