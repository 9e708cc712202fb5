// Two samples compared, as a study of controllers quotes them: the median
// with a bootstrap interval, and the Mann-Whitney U test of whether one
// sample tends to lie below the other. The definitions are scipy's
// (scipy.stats.mannwhitneyu, two-sided, method "auto"; scipy.stats.bootstrap,
// method "percentile"), against which tests/base/two_samples_test.cc checks.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace twbmr {

struct MannWhitney {
  double u = 0;       // U of the first sample: its rank sum less n1 (n1 + 1) / 2
  double p = 1;       // two-sided p-value
  bool exact = false; // from U's exact distribution (both samples of at most 8, no ties)
};

// NaN values are not allowed; +inf (a run that never settles) ranks last.
MannWhitney MannWhitneyU(const std::vector<double>& x, const std::vector<double>& y);

// The percentile bootstrap interval of the median at `level`, from
// `resamples` resamples with replacement drawn from a generator seeded with
// `seed`: the same numbers for the same sample, seed and count.
std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& x, int resamples, std::uint64_t seed,
                                                  double level = 0.95);

}  // namespace twbmr
