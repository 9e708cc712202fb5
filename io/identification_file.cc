#include "io/identification_file.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/job_reader.h"
#include "io/plant_file.h"
#include "io/yaml_reader.h"
#include "io/yaml_writer.h"
#include "objectives/identify_spec.h"

namespace twbmr {
void EmitIdentifiedRobot(YAML::Emitter& out, const IdentifiedRobot& r) {
  bool any_bias = false;
  for (const std::optional<double>& b : r.bias) any_bias = any_bias || b.has_value();
  if (r.delay || any_bias) {
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
    if (r.delay) out << YAML::Key << "delay" << YAML::Value << *r.delay;
    if (any_bias) {
      out << YAML::Key << "bias" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (int b = 0; b < kNumBiases; ++b) {
        if (r.bias[b]) EmitKeyFloat(out, kBiasChannelNames[b], *r.bias[b]);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (r.time_constant || r.torque_limit || r.motor || r.friction) {
    out << YAML::Key << "actuator" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (r.time_constant) EmitKeyFloat(out, "time_constant", *r.time_constant);
    if (r.torque_limit) EmitKeyFloat(out, "torque_limit", *r.torque_limit);
    if (r.motor) {
      out << YAML::Key << "motor" << YAML::Value << YAML::BeginMap;
      EmitKeyFloat(out, "stall_torque", r.motor->stall_torque);
      EmitKeyFloat(out, "no_load_speed", r.motor->no_load_speed);
      out << YAML::Key << "drive" << YAML::Value << (r.motor->drive == MotorDrive::kVoltage ? "voltage" : "current");
      out << YAML::EndMap;
    }
    if (r.friction) {
      out << YAML::Key << "friction" << YAML::Value << YAML::BeginMap;
      EmitKeyFloat(out, "coulomb", r.friction->coulomb);
      EmitKeyFloat(out, "smoothing", r.friction->smoothing);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
}

namespace {

void EmitEstimates(YAML::Emitter& out, const IdentificationFile& f) {
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const IdentificationFile::Estimate& e : f.estimates) {
    out << YAML::Key << e.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitKeyFloat(out, "value", e.value);
    if (e.at_bound.empty()) {
      EmitKeyFloat(out, "std", e.std_dev);
    } else {
      // The file's format asks a std of every estimate: at a bound, the one a
      // half-normal with this one-sided 95 % limit has (limit / 1.645).
      EmitKeyFloat(out, "std", std::abs(e.limit_95 - e.value) / 1.6448536269514722);
      out << YAML::Key << "at_bound" << YAML::Value << e.at_bound;
      EmitKeyFloat(out, e.at_bound == "lower" ? "upper_95" : "lower_95", e.limit_95);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "initial" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const IdentificationFile::Estimate& e : f.estimates) {
    if (e.initial) EmitKeyFloat(out, e.name.c_str(), *e.initial);
  }
  out << YAML::EndMap;
}

void EmitConsider(YAML::Emitter& out, const IdentificationFile::Consider& c) {
  out << YAML::Key << "consider" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (std::size_t j = 0; j < c.names.size(); ++j) {
    out << YAML::Key << c.names[j] << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitKeyFloat(out, "std", c.std_dev[j]);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "std_parts" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < c.estimates.size(); ++i) {
    out << YAML::Key << c.estimates[i] << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitKeyFloat(out, "noise", c.std_noise[i]);
    EmitKeyFloat(out, "consider", c.std_consider[i]);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "sensitivity" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < c.estimates.size(); ++i) {
    out << YAML::Key << c.estimates[i] << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (std::size_t j = 0; j < c.names.size(); ++j) {
      EmitKeyFloat(out, c.names[j].c_str(), c.sensitivity(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
}

void EmitCorrelation(YAML::Emitter& out, const IdentificationFile& f) {
  out << YAML::Key << "correlation" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const IdentificationFile::Estimate& e : f.estimates) out << e.name;
  out << YAML::EndSeq;
  out << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < f.correlation.rows(); ++i) {
    out << YAML::Flow << YAML::BeginSeq;
    for (int j = 0; j < f.correlation.cols(); ++j) out << YamlFloat{f.correlation(i, j)};
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void EmitFit(YAML::Emitter& out, const IdentificationFile::Fit& fit) {
  out << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "method" << YAML::Value << fit.method;
  out << YAML::Key << "residuals" << YAML::Value << fit.residuals;
  out << YAML::Key << "iterations" << YAML::Value << fit.iterations;
  out << YAML::Key << "termination" << YAML::Value << fit.termination;
  EmitKeyFloat(out, "initial_cost", fit.initial_cost);
  EmitKeyFloat(out, "final_cost", fit.final_cost);
  EmitKeyFloat(out, "condition", fit.condition);
  out << YAML::Key << "covariance" << YAML::Value << fit.covariance;
  EmitKeyFloat(out, "std_scale", fit.std_scale);
  out << YAML::Key << "rms" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [channel, rms] : fit.rms) EmitKeyFloat(out, channel.c_str(), rms);
  out << YAML::EndMap;
  if (fit.latency_profile) {
    out << YAML::Key << "latency_profile" << YAML::Value << YAML::BeginSeq;
    for (const IdentificationFile::LatencyRow& c : *fit.latency_profile) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "delay" << YAML::Value << c.delay;
      EmitKeyFloat(out, "cost", c.cost);
      EmitKeyFloat(out, "time_constant", c.time_constant);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

// The robot around the plant, in the keys a job gives it.
void EmitRobot(YAML::Emitter& out, const IdentificationFile& f) {
  EmitIdentifiedRobot(out, IdentifiedRobot{f.delay, f.bias, f.time_constant, std::nullopt, f.motor, f.friction});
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
// counts the rows the file holds that are not drawn (the latency, and
// estimates at a bound).
Eigen::MatrixXd ReadCorrelation(MapReader c, const std::vector<std::string>& names, int skipped) {
  const YAML::Node listed = c.Node("names");
  const YAML::Node matrix = c.Node("matrix");
  const int n = static_cast<int>(names.size());
  const int rows = n + skipped;
  if (!listed.IsSequence() || static_cast<int>(listed.size()) != rows) c.Fail("names", "must list the parameters' names");
  std::vector<int> at(n, -1);  // position in the matrix of names[i]
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < rows; ++k) {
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

std::string FormatIdentificationFile(const IdentificationFile& f) {
  YAML::Emitter out;
  out << YAML::Comment(f.title);
  out << YAML::BeginMap;
  EmitEstimates(out, f);
  EmitCorrelation(out, f);
  if (f.consider) EmitConsider(out, *f.consider);
  EmitFit(out, f.fit);
  out << YAML::Key << "interrupted" << YAML::Value << f.interrupted;
  out << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const std::string& w : f.warnings) out << YAML::DoubleQuoted << w;
  out << YAML::EndSeq;
  out << YAML::Key << "plant" << YAML::Value;
  EmitPlant(out, f.plant);
  EmitRobot(out, f);
  out << YAML::Key << "job" << YAML::Value << YAML::DoubleQuoted << f.job;
  out << YAML::Key << "job_hash" << YAML::Value << f.job_hash;
  out << YAML::Key << "log" << YAML::Value << YAML::DoubleQuoted << f.log;
  out << YAML::Key << "log_hash" << YAML::Value << f.log_hash;
  out << YAML::Key << "versions" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "twbmr" << YAML::Value << YAML::DoubleQuoted << TWBMR_VERSION;
  out << YAML::Key << "ceres" << YAML::Value << YAML::DoubleQuoted << f.ceres_version;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

IdentifiedRobot ReadIdentifiedRobot(const std::string& path) {
  MapReader root(LoadYamlFile(path), "", path);
  return ReadRobotBlocks(root);
}

IdentifiedRobot ReadRobotBlocks(MapReader& root) {
  IdentifiedRobot robot;
  if (root.Has("sensors")) {
    MapReader sensors = root.Map("sensors");
    int delay = -1;
    if (sensors.Read("delay", &delay)) {
      if (delay < 0) sensors.Fail("delay", fmt::format("must be >= 0, got {}", delay));
      robot.delay = delay;
    }
    if (sensors.Has("bias")) {
      MapReader bias = sensors.Map("bias");
      for (int b = 0; b < kNumBiases; ++b) {
        double value = 0;
        if (bias.Read(kBiasChannelNames[b], &value)) robot.bias[b] = value;
      }
      bias.Finish();
    }
    sensors.Finish();
  }
  if (root.Has("actuator")) {
    MapReader actuator = root.Map("actuator");
    double tau = 0;
    if (actuator.Read("time_constant", &tau)) {
      RequireNonNegative(actuator, "time_constant", tau);
      robot.time_constant = tau;
    }
    double limit = 0;
    if (actuator.Read("torque_limit", &limit)) {
      RequirePositive(actuator, "torque_limit", limit);
      robot.torque_limit = limit;
    }
    if (actuator.Has("motor")) robot.motor = ReadMotor(actuator.Map("motor"));
    if (actuator.Has("friction")) robot.friction = ReadFriction(actuator.Map("friction"));
  }
  return robot;
}

IdentifiedDistribution ReadIdentifiedDistribution(const std::string& path, double scale) {
  MapReader root(LoadYamlFile(path), "", path);
  if (!root.Has("parameters")) root.FailMissing("parameters");
  MapReader params = root.Map("parameters");
  IdentifiedDistribution id;
  id.file = path;
  id.scale = scale;
  // The latency is a whole number of samples, and an estimate at a bound has
  // a one-sided limit rather than a std: both are applied as they are, not
  // drawn (the job's `drift:` adds what a log cannot know).
  std::vector<std::string> names;
  int skipped = 0;
  for (const std::string& name : params.Keys()) {
    if (name == kDelayName || params.Map(name).Has("at_bound")) {
      ++skipped;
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
    if (index < 0) params.Fail(names[i], "unknown parameter (a plant parameter, sensors.bias.CHANNEL, actuator.time_constant, "
                                   "actuator.motor.stall_torque, actuator.motor.no_load_speed or actuator.friction.coulomb)");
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

PlantParams ReadPlantOf(const std::string& path, const PlantParams& base) {
  MapReader root(LoadYamlFile(path), "", path);
  if (!root.Has("plant")) root.FailMissing("plant");
  return ReadPlant(root.Map("plant"), base);
}

}  // namespace twbmr
