#include "core/gains.h"

#include <cmath>

#include <fmt/format.h>

namespace twbmr {

bool Gains::IsValid(std::string* key, std::string* error) const {
  const std::array<double, kNumGains> a = ToArray();
  for (int i = 0; i < kNumGains; ++i) {
    if (a[i] >= 0 && std::isfinite(a[i])) continue;
    *key = kGainNames[i];
    *error = fmt::format("must be a finite number >= 0, got {}", a[i]);
    return false;
  }
  return true;
}

}  // namespace twbmr
