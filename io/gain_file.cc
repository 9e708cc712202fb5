#include "io/gain_file.h"

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/identification_file.h"
#include "io/job_reader.h"
#include "io/yaml_reader.h"
#include "io/yaml_writer.h"

namespace twbmr {

void EmitGains(YAML::Emitter& out, const Gains& g) {
  const std::array<double, kNumGains> a = g.ToArray();
  out << YAML::Flow << YAML::BeginMap;
  for (int i = 0; i < kNumGains; ++i) EmitKeyFloat(out, kGainNames[i], a[i]);
  out << YAML::EndMap;
}

std::string FormatGainsFlow(const Gains& g) {
  YAML::Emitter out;
  EmitGains(out, g);
  return out.c_str();
}

void EmitLowpass(YAML::Emitter& out, const LowpassCutoffs& f) {
  if (!AnyLowpass(f)) return;
  out << YAML::Key << "lowpass" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (int i = 0; i < kStateSize; ++i) {
    if (f[i] > 0) EmitKeyFloat(out, kStateNames[i], f[i]);
  }
  out << YAML::EndMap;
}

std::string FormatGainFile(const GainFile& file, const std::string& comment) {
  YAML::Emitter out;
  out << YAML::Comment(comment);
  out << YAML::BeginMap << YAML::Key << "gains" << YAML::Value;
  EmitGains(out, file.gains);
  if (file.HasOptions()) {
    out << YAML::Key << "controller" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (file.type) out << YAML::Key << "type" << YAML::Value << ControllerTypeName(*file.type);
    if (file.boundary_layer) EmitKeyFloat(out, "boundary_layer", *file.boundary_layer);
    if (file.eps) EmitKeyFloat(out, "eps", *file.eps);
    if (file.lowpass) EmitLowpass(out, *file.lowpass);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {

// Provenance keys are kept as their text: a hand-written gain file may say
// anything there, and only export quotes them.
std::string ScalarText(const YAML::Node& root, const char* key) {
  const YAML::Node n = root[key];
  return n && n.IsScalar() ? n.Scalar() : std::string();
}

}  // namespace

GainFile ReadGainFile(const std::string& path) {
  const YAML::Node node = LoadYamlFile(path);
  MapReader root(node, "", path);
  if (!root.Has("gains")) root.FailMissing("gains");
  GainFile file;
  file.path = path;
  if (root.Has("controller")) {
    MapReader c = root.Map("controller");
    double value = 0;
    std::string type;
    if (c.Read("type", &type)) {
      ControllerType t{};
      if (!ParseControllerType(type, &t)) c.Fail("type", "expected ftsmc or hsmc, got '" + type + "'");
      file.type = t;
    }
    if (c.Read("boundary_layer", &value)) file.boundary_layer = value;
    if (c.Read("eps", &value)) file.eps = value;
    if (c.Has("lowpass")) file.lowpass = ReadLowpass(c.Map("lowpass"));
    // The file's own options; its cutoffs meet a job's Ts where they are applied.
    std::string key, problem;
    if (!file.Options().IsValid(&key, &problem)) c.Fail(key, problem);
    c.Finish();
  }
  file.gains = ReadGains(root.Map("gains"));
  if (root.Has("plant")) file.plant = ReadPlant(root.Map("plant"), PlantParams{});
  if (root.Has("tuned_for")) {
    MapReader t = root.Map("tuned_for");
    t.Read("identified", &file.identified);
    t.Read("identified_hash", &file.identified_hash);
    file.tuned_for = ReadRobotBlocks(t);
    t.Finish();
  }
  file.job = ScalarText(node, "job");
  file.job_hash = ScalarText(node, "job_hash");
  file.cost = ScalarText(node, "cost");
  return file;
}

void ApplyControllerOptions(const GainSet& set, Job* job, const std::string& source) {
  job->controller.boundary_layer = set.boundary_layer;
  job->controller.eps = set.eps;
  job->controller.lowpass = set.lowpass;
  for (Scenario& sc : job->scenarios) {
    sc = WithOptions(sc, set);
    std::string key, problem;
    if (!sc.controller.IsValid(&key, &problem)) {
      throw InputError(fmt::format("{}: controller.{}: {} (scenario '{}', Ts = {} s)", source, key, problem, sc.name,
                                   sc.controller.Ts));
    }
  }
}

void ApplyGainFileOptions(const GainFile& file, Job* job) {
  // A set of another controller than the job's (an HSMC set of a
  // comparison) runs that controller wherever the job runs its own.
  if (file.type && *file.type != job->controller.type) {
    for (Scenario& sc : job->scenarios) {
      if (sc.controller.type == job->controller.type) sc.controller.type = *file.type;
    }
    job->controller.type = *file.type;
  }
  GainSet set{file.gains, job->controller.boundary_layer, job->controller.eps, job->controller.lowpass};
  if (file.boundary_layer) set.boundary_layer = *file.boundary_layer;
  if (file.eps) set.eps = *file.eps;
  if (file.lowpass) set.lowpass = *file.lowpass;
  ApplyControllerOptions(set, job, file.path);
}

Gains LoadGainsFile(const std::string& path, Job* job) {
  const GainFile file = ReadGainFile(path);
  // The options the set was tuned with go with it (the gain file's controller:).
  if (job && file.HasOptions()) ApplyGainFileOptions(file, job);
  return file.gains;
}

}  // namespace twbmr
