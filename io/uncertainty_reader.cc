#include "io/uncertainty_reader.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <cmath>
#include <fmt/format.h>

#include "base/interrupt.h"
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

ParameterDistribution ReadDistribution(MapReader r, int param) {
  ParameterDistribution d;
  d.param = param;
  const std::vector<std::string> keys = r.Keys();
  if (keys.size() != 1) r.Fail(keys.empty() ? "normal" : keys.back(), "give exactly one of normal, uniform or relative");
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
  } else if (r.Has("relative")) {
    d.kind = ParameterDistribution::Kind::kRelative;
    MapReader n = r.Map("relative");
    if (!n.Read("std", &d.std_dev)) n.FailMissing("std");
    RequirePositive(n, "std", d.std_dev);
    n.Finish();
  }
  r.Finish();
  return d;
}

// How far a correlation read from a file may be from symmetric and from a
// unit diagonal: identify writes each entry to 17 digits, computed in two
// orders, so the two triangles can differ in the last digit.
constexpr double kCorrelationTolerance = 1e-12;

// A correlation matrix: finite entries in [-1, 1], a unit diagonal and
// symmetric, each within kCorrelationTolerance (positive definiteness is
// the covariance's Cholesky factorisation's check).
void CheckCorrelation(const MapReader& c, const Eigen::MatrixXd& R, const std::vector<std::string>& names,
                      const std::vector<int>& at) {
  const int n = static_cast<int>(R.rows());
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      const std::string entry = fmt::format("entry ({}, {}) ({} with {})", at[i], at[k], names[i], names[k]);
      if (!std::isfinite(R(i, k)) || std::abs(R(i, k)) > 1 + kCorrelationTolerance) {
        c.Fail("matrix", fmt::format("{} must be a finite number from -1 to 1, got {}", entry, R(i, k)));
      }
      if (i == k && std::abs(R(i, i) - 1) > kCorrelationTolerance) {
        c.Fail("matrix", fmt::format("{}: a correlation's diagonal is 1 (within {}), got {}", entry,
                                     kCorrelationTolerance, R(i, i)));
      }
      if (std::abs(R(i, k) - R(k, i)) > kCorrelationTolerance) {
        c.Fail("matrix", fmt::format("{} is {} but entry ({}, {}) is {}: a correlation is symmetric (within {})", entry,
                                     R(i, k), at[k], at[i], R(k, i), kCorrelationTolerance));
      }
    }
  }
}

// The correlation's rows and columns in the order of `names`; `skipped`
// names a row the file may hold that is not drawn (the latency).
Eigen::MatrixXd ReadCorrelation(MapReader c, const std::vector<std::string>& names, const std::string& skipped) {
  const YAML::Node listed = c.Node("names");
  const YAML::Node matrix = c.Node("matrix");
  const int n = static_cast<int>(names.size());
  const int rows = n + (skipped.empty() ? 0 : 1);
  if (!listed.IsSequence() || static_cast<int>(listed.size()) != rows) c.Fail("names", "must list the parameters' names");
  std::vector<int> at(n, -1);  // position in the matrix of names[i]
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      if (listed[k].Scalar() == names[i]) at[i] = k;
    }
    if (at[i] < 0) c.Fail("names", "does not list parameter '" + names[i] + "'");
  }
  if (!matrix.IsSequence() || static_cast<int>(matrix.size()) != rows) {
    c.Fail("matrix", fmt::format("must have {} rows", rows));
  }
  Eigen::MatrixXd R(n, n);
  for (int i = 0; i < n; ++i) {
    const YAML::Node row = matrix[at[i]];
    if (!row.IsSequence() || static_cast<int>(row.size()) != rows) {
      c.Fail("matrix", fmt::format("row {} must have {} entries", at[i], rows));
    }
    for (int k = 0; k < n; ++k) {
      try {
        R(i, k) = row[at[k]].as<double>();
      } catch (const YAML::Exception&) {
        c.Fail("matrix", "expected numbers, got " + Describe(row[at[k]]));
      }
    }
  }
  CheckCorrelation(c, R, names, at);
  return R;
}

}  // namespace

IdentifiedDistribution LoadIdentifiedDistribution(const std::string& path, double scale) {
  MapReader root(LoadYamlFile(path), "", path);
  if (!root.Has("parameters")) root.FailMissing("parameters");
  MapReader params = root.Map("parameters");
  IdentifiedDistribution id;
  id.file = path;
  id.scale = scale;
  // The latency is a whole number of samples: applied as it is, not drawn.
  std::vector<std::string> names;
  std::string skipped;
  for (const std::string& name : params.Keys()) {
    if (name == kDelayName) {
      skipped = name;
      params.Map(name);
    } else {
      names.push_back(name);
    }
  }
  const int n = static_cast<int>(names.size());
  if (n == 0) root.Fail("parameters", "lists no parameter");
  id.value.resize(n);
  Eigen::VectorXd std_dev(n);
  for (int i = 0; i < n; ++i) {
    const int index = RobotParamIndex(names[i]);
    if (index < 0) params.Fail(names[i], "unknown parameter (a plant parameter, sensors.bias.CHANNEL or actuator.time_constant)");
    id.params.push_back(index);
    MapReader e = params.Map(names[i]);
    if (!e.Read("value", &id.value[i])) e.FailMissing("value");
    if (!e.Read("std", &std_dev[i])) e.FailMissing("std");
    RequirePositive(e, "std", std_dev[i]);
  }
  const Eigen::MatrixXd R = root.Has("correlation") ? ReadCorrelation(root.Map("correlation"), names, skipped)
                                                    : Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd cov = std_dev.asDiagonal() * R * std_dev.asDiagonal();
  const Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success) {
    root.Fail(root.Has("correlation") ? "correlation" : "parameters", "the covariance is not positive definite");
  }
  id.cholesky = llt.matrixL();
  return id;
}

void CheckDraws(const Uncertainty& u, const PlantParams& nominal, int n, const std::string& where) {
  for (int j = 0; j < n; ++j) {
    if (j % 1024 == 0) ThrowIfInterrupted();  // a million draws take about a second
    try {
      DrawParameters(u, nominal, j);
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
  if (!file.empty()) u.identified.push_back(LoadIdentifiedDistribution(file, scale));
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
  CheckDraws(u, nominal, u.samples, Where(r.file(), r.node()) + ": " + r.path());
  r.Finish();
  return u;
}

}  // namespace twbmr
