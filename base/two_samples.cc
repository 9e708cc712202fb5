#include "base/two_samples.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "base/statistics.h"

namespace twbmr {
namespace {

// Mid-ranks (1-based) of the pooled samples, and the tie term sum (t^3 - t).
std::vector<double> MidRanks(const std::vector<double>& pooled, double* ties) {
  const std::size_t n = pooled.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pooled[a] < pooled[b]; });
  std::vector<double> rank(n);
  *ties = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && pooled[order[j + 1]] == pooled[order[i]]) ++j;
    const double mid = 0.5 * static_cast<double>(i + j) + 1;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mid;
    const double t = static_cast<double>(j - i + 1);
    *ties += t * t * t - t;
    i = j + 1;
  }
  return rank;
}

// P(U >= u) under the null hypothesis, from the count of arrangements of n1
// and n2 values giving each U (U of the first sample is the number of
// (x, y) pairs with x > y).
double ExactUpperTail(int n1, int n2, int u) {
  // count[a][b][k]: arrangements of a x's and b y's with U = k, built up one
  // value at a time (the largest is an x, adding b to U, or a y).
  const int top = n1 * n2;
  std::vector<std::vector<std::vector<double>>> count(
      n1 + 1, std::vector<std::vector<double>>(n2 + 1, std::vector<double>(top + 1, 0)));
  for (int a = 0; a <= n1; ++a) {
    for (int b = 0; b <= n2; ++b) {
      if (a == 0 || b == 0) {
        count[a][b][0] = 1;
        continue;
      }
      for (int k = 0; k <= a * b; ++k) count[a][b][k] = (k >= b ? count[a - 1][b][k - b] : 0) + count[a][b - 1][k];
    }
  }
  double all = 0, tail = 0;
  for (int k = 0; k <= top; ++k) {
    all += count[n1][n2][k];
    if (k >= u) tail += count[n1][n2][k];
  }
  return tail / all;
}

}  // namespace

MannWhitney MannWhitneyU(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> pooled = x;
  pooled.insert(pooled.end(), y.begin(), y.end());
  double ties = 0;
  const std::vector<double> rank = MidRanks(pooled, &ties);
  const double n1 = static_cast<double>(x.size()), n2 = static_cast<double>(y.size()), n = n1 + n2;
  double r1 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) r1 += rank[i];
  MannWhitney out;
  out.u = r1 - n1 * (n1 + 1) / 2;
  const double u = std::max(out.u, n1 * n2 - out.u);
  out.exact = ties == 0 && x.size() <= 8 && y.size() <= 8;
  if (out.exact) {
    out.p = std::min(1.0, 2 * ExactUpperTail(static_cast<int>(x.size()), static_cast<int>(y.size()), static_cast<int>(std::lround(u))));
    return out;
  }
  // The normal approximation with the tie correction and a continuity correction of 1/2.
  const double mean = n1 * n2 / 2;
  const double sd = std::sqrt(n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))));
  const double z = sd > 0 ? (u - mean - 0.5) / sd : 0;
  out.p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
  return out;
}

std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& x, int resamples, std::uint64_t seed,
                                                  double level) {
  if (x.empty() || resamples < 1) return {NAN, NAN};
  std::mt19937_64 rng(seed);
  std::vector<double> medians(static_cast<std::size_t>(resamples));
  std::vector<double> draw(x.size());
  for (double& m : medians) {
    for (double& d : draw) {
      // An index from the generator's top 53 bits: the same on every platform.
      d = x[static_cast<std::size_t>(std::ldexp(static_cast<double>(rng() >> 11), -53) * static_cast<double>(x.size()))];
    }
    m = Median(draw);
  }
  const double tail = (1 - level) / 2;
  const std::array<double, 2> q = Quantiles(std::move(medians), std::array<double, 2>{tail, 1 - tail});
  return {q[0], q[1]};
}

}  // namespace twbmr
