#include "io/identify_reader.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "io/job_reader.h"

namespace twbmr {
namespace {

// Parameters identification may free: not the geometry (D, R) nor gravity,
// which a user measures with a ruler or knows.
bool MayBeFree(const std::string& name) {
  for (const char* n : {"m_p", "c", "I_A", "I_B", "I_C", "J", "K", "L", "m_w"}) {
    if (name == n) return true;
  }
  return false;
}

FreeParameter ReadFreeParameter(MapReader r, int index, double nominal) {
  FreeParameter f;
  f.param = index;
  f.initial = nominal;
  r.Read("initial", &f.initial);
  if (!r.Read("lower", &f.lower)) r.FailMissing("lower");
  if (!r.Read("upper", &f.upper)) r.FailMissing("upper");
  if (f.lower < 0) r.Fail("lower", fmt::format("a physical parameter cannot be negative, got {}", f.lower));
  if (!(f.lower < f.upper)) r.Fail("upper", fmt::format("must be above lower ({}), got {}", f.lower, f.upper));
  if (!(f.initial >= f.lower && f.initial <= f.upper)) {
    r.Fail("initial", fmt::format("must lie in [{}, {}], got {}", f.lower, f.upper, f.initial));
  }
  r.Finish();
  return f;
}

NoiseLevels ReadNoise(MapReader r, bool allow_zero) {
  NoiseLevels n;
  for (int i = 0; i < kNumLogChannels; ++i) {
    if (!r.Read(kLogChannelNames[i], &n.sigma[i])) continue;
    if (allow_zero) {
      RequireNonNegative(r, kLogChannelNames[i], n.sigma[i]);
    } else {
      RequirePositive(r, kLogChannelNames[i], n.sigma[i]);
    }
  }
  r.Finish();
  return n;
}

void ReadLoss(MapReader r, IdentifySpec* spec) {
  std::string type = "none";
  r.Read("type", &type);
  if (type == "none") {
    spec->loss = LossType::kNone;
  } else if (type == "huber") {
    spec->loss = LossType::kHuber;
  } else if (type == "cauchy") {
    spec->loss = LossType::kCauchy;
  } else {
    r.Fail("type", "expected none, huber or cauchy, got '" + type + "'");
  }
  if (r.Read("scale", &spec->loss_scale)) RequirePositive(r, "scale", spec->loss_scale);
  r.Finish();
}

}  // namespace

IdentifySpec ReadIdentify(MapReader r, const PlantParams& nominal, const std::string& job_file) {
  IdentifySpec spec;
  if (r.Read("log", &spec.log) && !spec.log.empty()) {
    const std::filesystem::path log(spec.log);
    if (log.is_relative()) spec.log = (std::filesystem::path(job_file).parent_path() / log).string();
  }
  std::string method = "equation_error";
  r.Read("method", &method);
  if (method == "equation_error") {
    spec.method = IdentifyMethod::kEquationError;
  } else if (method == "multiple_shooting") {
    spec.method = IdentifyMethod::kMultipleShooting;
  } else {
    r.Fail("method", "expected equation_error or multiple_shooting, got '" + method + "'");
  }
  if (!r.Has("free")) r.FailMissing("free");
  MapReader free = r.Map("free");
  const std::vector<std::string> names = free.Keys();
  if (names.empty()) r.Fail("free", "names no parameter to identify");
  for (const std::string& name : names) {
    if (!MayBeFree(name)) free.Fail(name, "cannot be identified: expected one of m_p c I_A I_B I_C J K L m_w");
    const int index = PlantParamIndex(name);
    spec.free.push_back(ReadFreeParameter(free.Map(name), index, PlantParamAt(nominal, index)));
  }
  free.Finish();
  // In the order of kPlantParamNames, the order of the tangent space of the
  // parameter block.
  std::sort(spec.free.begin(), spec.free.end(), [](const FreeParameter& a, const FreeParameter& b) { return a.param < b.param; });
  if (r.Has("noise")) spec.noise = ReadNoise(r.Map("noise"), false);
  if (r.Has("loss")) ReadLoss(r.Map("loss"), &spec);
  if (r.Read("window", &spec.window) && (spec.window < 5 || spec.window % 2 == 0)) {
    r.Fail("window", fmt::format("must be an odd number of samples >= 5, got {}", spec.window));
  }
  if (r.Read("order", &spec.order) && (spec.order < 2 || spec.order >= spec.window - 1)) {
    r.Fail("order", fmt::format("must be >= 2 and below window - 1 ({}), got {}", spec.window - 1, spec.order));
  }
  if (r.Read("segment", &spec.segment)) RequirePositive(r, "segment", spec.segment);
  if (r.Read("max_iterations", &spec.max_iterations) && spec.max_iterations < 1) {
    r.Fail("max_iterations", fmt::format("must be >= 1, got {}", spec.max_iterations));
  }
  r.Finish();
  return spec;
}

LogSpec ReadLogSpec(MapReader r) {
  LogSpec spec;
  r.Read("scenario", &spec.scenario);
  int seed = 1;
  if (r.Read("seed", &seed)) {
    if (seed < 0) r.Fail("seed", fmt::format("must be >= 0, got {}", seed));
    spec.seed = static_cast<unsigned long>(seed);
  }
  if (r.Has("noise")) spec.noise = ReadNoise(r.Map("noise"), true);
  if (r.Has("outliers")) {
    MapReader o = r.Map("outliers");
    if (o.Read("fraction", &spec.outlier_fraction) && (spec.outlier_fraction < 0 || spec.outlier_fraction > 1)) {
      o.Fail("fraction", fmt::format("must lie in [0, 1], got {}", spec.outlier_fraction));
    }
    if (o.Read("size", &spec.outlier_size)) RequirePositive(o, "size", spec.outlier_size);
    o.Finish();
  }
  r.Finish();
  return spec;
}

PlantParams LoadPlantFile(const std::string& path, const PlantParams& base) {
  MapReader root(LoadYamlFile(path), "", path);
  if (!root.Has("plant")) root.FailMissing("plant");
  return ReadPlant(root.Map("plant"), base);
}

}  // namespace twbmr
