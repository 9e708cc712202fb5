// The optimizer's coordinates of one stage: the free gains, each on a linear
// or log scale, the frozen ones held at their current values.
#pragma once

#include <vector>

#include "core/gain_set.h"
#include "job/tuning_spec.h"

namespace twbmr {

class SearchSpace {
 public:
  // options_tuned: an earlier stage tuned the controller options, so they
  // go with every evaluation even where this stage holds them.
  SearchSpace(std::vector<GainBound> free, const GainSet& frozen, bool options_tuned = false)
      : free_(std::move(free)), frozen_(frozen), options_tuned_(options_tuned) {}

  int dimension() const { return static_cast<int>(free_.size()); }
  std::vector<double> Lower() const;
  std::vector<double> Upper() const;

  GainSet ToGainSet(const double* z) const;
  // The set's coordinates, clamped into the bounds.
  std::vector<double> FromGainSet(const GainSet& g) const;
  // Whether a coordinate is a controller option (boundary_layer, eps, a cutoff).
  bool FreesOptions() const;
  // Whether evaluations carry the set's options (freed here or before).
  bool AppliesOptions() const { return options_tuned_ || FreesOptions(); }
  // A point drawn uniformly in the coordinates from u in [0, 1)^n.
  std::vector<double> FromUnit(const std::vector<double>& u) const;
  // A point drawn from u in [0, 1)^n in the box of the given fraction of each
  // range around centre, clipped to the bounds.
  std::vector<double> Around(const std::vector<double>& centre, const std::vector<double>& u, double spread) const;

 private:
  std::vector<GainBound> free_;
  GainSet frozen_;
  bool options_tuned_;
};

}  // namespace twbmr
