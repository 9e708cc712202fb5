#include "tuner/screening.h"

#include <algorithm>
#include <numeric>

#include <pagmo/utils/discrepancy.hpp>

namespace twbmr {

std::vector<std::vector<double>> ScreeningDesign(const SearchSpace& space, const std::vector<double>& current, int n,
                                                 double spread) {
  std::vector<std::vector<double>> points;
  if (n <= 0) return points;
  points.push_back(current);
  pagmo::halton halton(static_cast<unsigned>(space.dimension()), 1u);
  for (int i = 1; i < n; ++i) points.push_back(spread >= 1 ? space.FromUnit(halton()) : space.Around(current, halton(), spread));
  return points;
}

std::vector<int> BestIndices(const std::vector<double>& costs, int k) {
  std::vector<int> order(costs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs[a] < costs[b]; });
  order.resize(std::min(order.size(), static_cast<std::size_t>(k)));
  return order;
}

}  // namespace twbmr
