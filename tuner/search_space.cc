#include "tuner/search_space.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace twbmr {
namespace {

double Coord(const GainBound& b, double gain) { return b.log_scale ? std::log(gain) : gain; }

}  // namespace

std::vector<double> SearchSpace::Lower() const {
  std::vector<double> lo;
  for (const GainBound& b : free_) lo.push_back(Coord(b, b.lower));
  return lo;
}

std::vector<double> SearchSpace::Upper() const {
  std::vector<double> hi;
  for (const GainBound& b : free_) hi.push_back(Coord(b, b.upper));
  return hi;
}


GainSet SearchSpace::ToGainSet(const double* z) const {
  std::array<double, kNumFree> a = FreeCoordinates(frozen_);
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const GainBound& b = free_[i];
    a[b.gain_index] = std::clamp(b.log_scale ? std::exp(z[i]) : z[i], b.lower, b.upper);
  }
  std::array<double, kNumGains> g;
  std::copy(a.begin(), a.begin() + kNumGains, g.begin());
  GainSet set{Gains::FromArray(g), a[kFreeBoundaryLayer], a[kFreeEps], {}};
  std::copy(a.begin() + kFreeLowpass, a.end(), set.lowpass.begin());
  return set;
}

std::vector<double> SearchSpace::FromGainSet(const GainSet& s) const {
  const std::array<double, kNumFree> a = FreeCoordinates(s);
  std::vector<double> z;
  for (const GainBound& b : free_) z.push_back(Coord(b, std::clamp(a[b.gain_index], b.lower, b.upper)));
  return z;
}

bool SearchSpace::FreesOptions() const {
  return std::any_of(free_.begin(), free_.end(), [](const GainBound& b) { return b.gain_index >= kNumGains; });
}

std::vector<double> SearchSpace::FromUnit(const std::vector<double>& u) const {
  const std::vector<double> lo = Lower(), hi = Upper();
  std::vector<double> z(lo.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = lo[i] + u[i] * (hi[i] - lo[i]);
  return z;
}

std::vector<double> SearchSpace::Around(const std::vector<double>& centre, const std::vector<double>& u,
                                        double spread) const {
  const std::vector<double> lo = Lower(), hi = Upper();
  std::vector<double> z(lo.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    z[i] = std::clamp(centre[i] + (u[i] - 0.5) * spread * (hi[i] - lo[i]), lo[i], hi[i]);
  }
  return z;
}

}  // namespace twbmr
