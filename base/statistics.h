// Order statistics and proportions the reports quote: quantiles, the
// median, and the Wilson interval of a success fraction.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace twbmr {

// Quantiles qs (ascending) of values, linear between order statistics; nan
// when empty. Each order statistic is selected, not sorted for: the
// envelopes take three of every row of thousands of samples.
template <std::size_t N>
 std::array<double, N> Quantiles(std::vector<double> values, const std::array<double, N>& qs) {
  std::array<double, N> out;
  if (values.empty()) {
    out.fill(std::nan(""));
    return out;
  }
  const auto at = [&](std::size_t i) { return values.begin() + static_cast<std::ptrdiff_t>(i); };
  std::size_t sorted_to = 0;  // values[sorted_to - 1] is in its sorted place, none after it smaller
  for (std::size_t k = 0; k < N; ++k) {
    const double position = qs[k] * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(position));
    if (lo >= sorted_to) {
      std::nth_element(at(sorted_to), at(lo), values.end());
      sorted_to = lo + 1;
    }
    const double low = values[lo];
    const double high = lo + 1 < values.size() ? *std::min_element(at(lo + 1), values.end()) : low;
    const double fraction = position - static_cast<double>(lo);
    // Exact order statistics stay exact, and "never" (+inf) stays never.
    out[k] = fraction == 0 || high == low ? low : low + fraction * (high - low);
  }
  return out;
}

// The median: the 0.5 quantile, the mean of the two middle values of an
// even count; nan when empty.
inline double Median(std::vector<double> values) { return Quantiles(std::move(values), std::array<double, 1>{0.5})[0]; }

// Wilson score interval of k successes in n trials at 95 %.
inline std::pair<double, double> WilsonInterval(int k, int n) {
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  // At k = 0 or k = n the interval reaches 0 or 1 exactly; round-off would not say so.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace twbmr
