// The numbers of the YAML files twbmr writes read back bit for bit, and in a
// form YAML 1.1 readers (PyYAML) take as floats.
#include "io/yaml_writer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <regex>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace twbmr {
namespace {

// The float pattern of the YAML 1.1 resolver (PyYAML's), without its
// sexagesimal form: a '.' in the mantissa and a signed exponent.
const std::regex kYaml11Float(R"([-+]?([0-9][0-9_]*)?\.[0-9_]*([eE][-+][0-9]+)?|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");

std::uint64_t Bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double ThroughYamlCpp(double x) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  EmitKeyFloat(out, "x", x);
  out << YAML::EndMap;
  return YAML::Load(out.c_str())["x"].as<double>();
}

TEST(YamlFloat, EveryDoubleReadsBackBitForBitAndLooksLikeAYaml11Float) {
  std::mt19937_64 rng(11);
  std::vector<double> values = {0.0, -0.0, 1.0, 3.0, -2.0, 1e-05, 0.1, 1e22, 1e23, 2.5e-300, 123456789012345680.0,
                                std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::epsilon()};
  for (int i = 0; i < 20000; ++i) {
    double x;
    const std::uint64_t bits = rng();
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) values.push_back(x);
  }
  for (double x : values) {
    const std::string text = YamlFloatText(x);
    ASSERT_TRUE(std::regex_match(text, kYaml11Float)) << text;
    ASSERT_EQ(Bits(ThroughYamlCpp(x)), Bits(x)) << text;
  }
}

TEST(YamlFloat, NonFiniteValuesAreYamlsOwnWords) {
  EXPECT_EQ(YamlFloatText(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(YamlFloatText(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(YamlFloatText(std::nan("")), ".nan");
  EXPECT_TRUE(std::isinf(ThroughYamlCpp(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(ThroughYamlCpp(std::nan(""))));
}

TEST(YamlFloat, SmallAndWholeNumbersKeepTheirValueAndGainAPoint) {
  EXPECT_EQ(YamlFloatText(1e-05), "1.0e-05");
  EXPECT_EQ(YamlFloatText(3.0), "3.0");
  EXPECT_EQ(YamlFloatText(0.25), "0.25");
  EXPECT_EQ(YamlFloatText(-1.5e+20), "-1.5e+20");
}

}  // namespace
}  // namespace twbmr
