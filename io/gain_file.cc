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

std::string FormatGainFile(const GainFile& file, const std::string& comment) {
  YAML::Emitter out;
  out << YAML::Comment(comment);
  out << YAML::BeginMap << YAML::Key << "gains" << YAML::Value;
  EmitGains(out, file.gains);
  if (file.boundary_layer || file.eps) {
    out << YAML::Key << "controller" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (file.boundary_layer) EmitKeyFloat(out, "boundary_layer", *file.boundary_layer);
    if (file.eps) EmitKeyFloat(out, "eps", *file.eps);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace twbmr
