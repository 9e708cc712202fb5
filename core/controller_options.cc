#include "core/controller.h"

#include <cmath>

#include <fmt/format.h>

namespace twbmr {

bool ControllerOptions::IsValid(std::string* key, std::string* error) const {
  const auto refuse = [&](std::string k, std::string what) {
    *key = std::move(k);
    *error = std::move(what);
    return false;
  };
  if (!(Ts > 0)) return refuse("Ts", fmt::format("must be > 0, got {}", Ts));
  if (substeps < 1) return refuse("substeps", fmt::format("must be >= 1, got {}", substeps));
  const std::pair<const char*, int> exponents[4] = {{"q1", q1}, {"p1", p1}, {"q2", q2}, {"p2", p2}};
  for (const auto& [name, n] : exponents) {
    if (n <= 0 || n % 2 == 0) return refuse(name, fmt::format("must be a positive odd integer, got {}", n));
  }
  if (q1 >= p1) return refuse("q1", fmt::format("needs q1 < p1, got q1 = {}, p1 = {}", q1, p1));
  if (q2 >= p2) return refuse("q2", fmt::format("needs q2 < p2, got q2 = {}, p2 = {}", q2, p2));
  if (!(eps > 0)) return refuse("eps", fmt::format("must be > 0, got {}", eps));
  if (!(boundary_layer >= 0)) return refuse("boundary_layer", fmt::format("must be >= 0, got {}", boundary_layer));
  if (torque_limit && !(*torque_limit > 0)) return refuse("torque_limit", fmt::format("must be > 0, got {}", *torque_limit));
  for (int i = 0; i < kStateSize; ++i) {
    // 0 leaves the channel unfiltered; a cutoff is positive and finite.
    if (!(lowpass[i] >= 0) || !std::isfinite(lowpass[i])) {
      return refuse(std::string("lowpass.") + kStateNames[i], fmt::format("must be > 0, got {}", lowpass[i]));
    }
  }
  const int at = ChannelAtNyquist(lowpass, Ts);
  if (at >= 0) {
    return refuse(std::string("lowpass.") + kStateNames[at],
                  fmt::format("the cutoff of {} ({} Hz) must be below the Nyquist rate 1/(2 Ts) = {} Hz", kStateNames[at],
                              lowpass[at], NyquistRate(Ts)));
  }
  return true;
}

}  // namespace twbmr
