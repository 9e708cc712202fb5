// Numbers in the YAML files twbmr writes. yaml-cpp's emitter lays the files
// out; every double goes through YamlFloat, in a form that YAML 1.1 readers
// (PyYAML: a float needs a '.' and a signed exponent) and YAML 1.2 readers
// (yaml-cpp) both take as a float, and that reads back to the same bits.
#pragma once

#include <string>

#include <yaml-cpp/emitter.h>

namespace twbmr {

// Shortest round-trip digits with a '.' in the mantissa: 1.0e-05, 3.0, 0.25,
// 1.5e+20; .nan, .inf and -.inf where the value is not finite.
std::string YamlFloatText(double x);

struct YamlFloat {
  double value;
};

inline YAML::Emitter& operator<<(YAML::Emitter& out, YamlFloat f) { return out << YamlFloatText(f.value); }

// A key and its float value inside a map.
inline void EmitKeyFloat(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << YamlFloat{value};
}

}  // namespace twbmr
