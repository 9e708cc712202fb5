#include "io/gain_file.h"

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
    if (file.boundary_layer) EmitKeyFloat(out, "boundary_layer", *file.boundary_layer);
    if (file.eps) EmitKeyFloat(out, "eps", *file.eps);
    if (file.lowpass) EmitLowpass(out, *file.lowpass);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace twbmr
