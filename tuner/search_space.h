// The optimizer's coordinates of one stage: the free gains, each on a linear
// or log scale, the frozen ones held at their current values.
#pragma once

#include <vector>

#include "core/gains.h"
#include "io/tuning_spec.h"

namespace twbmr {

class SearchSpace {
 public:
  SearchSpace(std::vector<GainBound> free, const Gains& frozen) : free_(std::move(free)), frozen_(frozen) {}

  int dimension() const { return static_cast<int>(free_.size()); }
  std::vector<double> Lower() const;
  std::vector<double> Upper() const;

  Gains ToGains(const double* z) const;
  // The gains' coordinates, clamped into the bounds.
  std::vector<double> FromGains(const Gains& g) const;
  // A point drawn uniformly in the coordinates from u in [0, 1)^n.
  std::vector<double> FromUnit(const std::vector<double>& u) const;
  // A point drawn from u in [0, 1)^n in the box of the given fraction of each
  // range around centre, clipped to the bounds.
  std::vector<double> Around(const std::vector<double>& centre, const std::vector<double>& u, double spread) const;

 private:
  std::vector<GainBound> free_;
  Gains frozen_;
};

}  // namespace twbmr
