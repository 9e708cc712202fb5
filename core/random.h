// A small, fully specified random generator (SplitMix64), so that start points
// and synthetic noise are the same on every platform and standard library
// (std::normal_distribution is not specified bit for bit). The sensors' noise
// of the lanes (core/lane_kernel.cc) draws the same stream, a lane each.
#pragma once

#include <cmath>
#include <cstdint>

namespace twbmr {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}

  std::uint64_t Next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  // Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  // Standard normal by Box-Muller (one of the pair; simple and exact enough).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // in (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t s_;
};

}  // namespace twbmr
