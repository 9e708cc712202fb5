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

}  // namespace twbmr
