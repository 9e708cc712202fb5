#include "apps/command.h"

#include "base/input_error.h"
#include "io/yaml_reader.h"

namespace twbmr {

std::uint64_t ParseSeedOption(const std::string& text) {
  std::uint64_t seed = 0;
  if (!ParseUint64(text, &seed)) {
    throw InputError("--seed: expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
  }
  return seed;
}

}  // namespace twbmr
