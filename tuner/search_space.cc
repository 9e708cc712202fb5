#include "tuner/search_space.h"

#include <algorithm>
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

Gains SearchSpace::ToGains(const double* z) const {
  std::array<double, kNumGains> a = frozen_.ToArray();
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const GainBound& b = free_[i];
    a[b.gain_index] = std::clamp(b.log_scale ? std::exp(z[i]) : z[i], b.lower, b.upper);
  }
  return Gains::FromArray(a);
}

std::vector<double> SearchSpace::FromGains(const Gains& g) const {
  const std::array<double, kNumGains> a = g.ToArray();
  std::vector<double> z;
  for (const GainBound& b : free_) z.push_back(Coord(b, std::clamp(a[b.gain_index], b.lower, b.upper)));
  return z;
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
