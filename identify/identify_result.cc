#include "identify/identify_result.h"

#include <iterator>

#include <ceres/version.h>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/plant_file.h"
#include "io/yaml_writer.h"

namespace twbmr {
namespace {

const char* MethodName(IdentifyMethod m) {
  return m == IdentifyMethod::kEquationError ? "equation_error" : "multiple_shooting";
}


void EmitEstimates(YAML::Emitter& out, const IdentifyResult& r) {
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const ParameterEstimate& e : r.estimates) {
    out << YAML::Key << EstimateName(e.param) << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitKeyFloat(out, "value", e.value);
    EmitKeyFloat(out, "std", e.std_dev);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "initial" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const ParameterEstimate& e : r.estimates) {
    if (e.param != kDelayParam) EmitKeyFloat(out, EstimateName(e.param).c_str(), e.initial);
  }
  out << YAML::EndMap;
}

void EmitCorrelation(YAML::Emitter& out, const IdentifyResult& r) {
  out << YAML::Key << "correlation" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const ParameterEstimate& e : r.estimates) out << EstimateName(e.param);
  out << YAML::EndSeq;
  out << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < r.correlation.rows(); ++i) {
    out << YAML::Flow << YAML::BeginSeq;
    for (int j = 0; j < r.correlation.cols(); ++j) out << YamlFloat{r.correlation(i, j)};
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void EmitFit(YAML::Emitter& out, const IdentifyResult& r) {
  out << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "method" << YAML::Value << MethodName(r.method);
  out << YAML::Key << "residuals" << YAML::Value << r.residuals;
  out << YAML::Key << "iterations" << YAML::Value << r.iterations;
  out << YAML::Key << "termination" << YAML::Value << r.termination;
  EmitKeyFloat(out, "initial_cost", r.initial_cost);
  EmitKeyFloat(out, "final_cost", r.final_cost);
  EmitKeyFloat(out, "condition", r.condition);
  out << YAML::Key << "covariance" << YAML::Value << r.covariance;
  EmitKeyFloat(out, "std_scale", r.std_scale);
  out << YAML::Key << "rms" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (std::size_t c = 0; c < r.channels.size(); ++c) EmitKeyFloat(out, r.channels[c].c_str(), r.rms[c]);
  out << YAML::EndMap;
  if (r.delay_profiled) {
    out << YAML::Key << "latency_profile" << YAML::Value << YAML::BeginSeq;
    for (const LatencyCandidate& c : r.profile) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "delay" << YAML::Value << c.delay;
      EmitKeyFloat(out, "cost", c.cost);
      EmitKeyFloat(out, "time_constant", c.time_constant);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

bool Estimated(const IdentifyResult& r, int param) {
  for (const ParameterEstimate& e : r.estimates) {
    if (e.param == param) return true;
  }
  return false;
}

// The robot around the plant, in the keys a job gives it: what --identified
// applies to every scenario.
void EmitRobot(YAML::Emitter& out, const IdentifyResult& r) {
  bool any_bias = false;
  for (int b = 0; b < kNumBiases; ++b) any_bias = any_bias || Estimated(r, kBiasAlpha + b);
  if (r.delay_profiled || any_bias) {
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
    if (r.delay_profiled) out << YAML::Key << "delay" << YAML::Value << r.delay;
    if (any_bias) {
      out << YAML::Key << "bias" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (int b = 0; b < kNumBiases; ++b) {
        if (Estimated(r, kBiasAlpha + b)) EmitKeyFloat(out, kBiasChannelNames[b], r.bias[b]);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (Estimated(r, kActuatorTau)) {
    out << YAML::Key << "actuator" << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitKeyFloat(out, "time_constant", r.time_constant);
    out << YAML::EndMap;
  }
}

}  // namespace

std::string FormatIdentifyYaml(const IdentifyResult& r, const IdentifyProvenance& p) {
  YAML::Emitter out;
  out << YAML::Comment(
      fmt::format("{} identified by twbmr identify{}.", r.delay_profiled || Estimated(r, kActuatorTau) ? "Robot parameters" : "Plant parameters",
                  r.interrupted ? " (INTERRUPTED: best so far)" : ""));
  out << YAML::BeginMap;
  EmitEstimates(out, r);
  EmitCorrelation(out, r);
  EmitFit(out, r);
  out << YAML::Key << "interrupted" << YAML::Value << r.interrupted;
  out << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const std::string& w : r.warnings) out << YAML::DoubleQuoted << w;
  out << YAML::EndSeq;
  out << YAML::Key << "plant" << YAML::Value;
  EmitPlant(out, r.plant);
  EmitRobot(out, r);
  out << YAML::Key << "job" << YAML::Value << YAML::DoubleQuoted << p.job_file;
  out << YAML::Key << "job_hash" << YAML::Value << p.job_hash;
  out << YAML::Key << "log" << YAML::Value << YAML::DoubleQuoted << p.log_file;
  out << YAML::Key << "log_hash" << YAML::Value << p.log_hash;
  out << YAML::Key << "versions" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "twbmr" << YAML::Value << YAML::DoubleQuoted << TWBMR_VERSION;
  out << YAML::Key << "ceres" << YAML::Value << YAML::DoubleQuoted << CERES_VERSION_STRING;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string FormatEstimatesTable(const IdentifyResult& r) {
  std::string s = "| parameter | initial | estimate | std | relative std |\n|---|---:|---:|---:|---:|\n";
  for (const ParameterEstimate& e : r.estimates) {
    s += fmt::format("| {} | {:.6g} | {:.6g} | {:.3g} | {} |\n", EstimateName(e.param), e.initial, e.value, e.std_dev,
                     e.RelativeStd());
  }
  return s;
}

}  // namespace twbmr
