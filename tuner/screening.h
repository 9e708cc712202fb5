// The screening phase of a stage: a quasi-random (Halton) design over the
// stage's box, in search coordinates (so a log-scaled gain is sampled
// log-uniformly), evaluated in batches; its best points become the stage's
// starts. Screening is what makes a cheap baseline strong on this landscape:
// a plateau of sets that fall, and a settling time that moves in steps.
#pragma once

#include <cstdint>
#include <vector>

#include "tuner/search_space.h"

namespace twbmr {

// The current point first, then the first n - 1 points of the Halton
// sequence (its origin skipped), over the whole box, or with spread < 1 over
// the box of that fraction of each range around the current point (a stage
// that refines what an earlier one found). The design is the same for every
// tuning seed: a space-filling design needs no randomness, and a random
// rotation of it was what most set the seeds' results apart
// (docs/search.md). The seed enters the searches that start from its best
// points.
std::vector<std::vector<double>> ScreeningDesign(const SearchSpace& space, const std::vector<double>& current, int n,
                                                 double spread = 1);

// Indices of the k lowest costs, ties going to the lower index.
std::vector<int> BestIndices(const std::vector<double>& costs, int k);

}  // namespace twbmr
