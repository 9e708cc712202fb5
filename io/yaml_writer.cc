#include "io/yaml_writer.h"

#include <cmath>

#include <fmt/format.h>

namespace twbmr {

std::string YamlFloatText(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::string s = fmt::format("{}", x);  // shortest digits that read back exactly
  const std::size_t e = s.find('e');
  const std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') == std::string::npos) s.insert(e == std::string::npos ? s.size() : e, ".0");
  return s;  // fmt always signs the exponent (e-05, e+20), as YAML 1.1 wants
}

}  // namespace twbmr
