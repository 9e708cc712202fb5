#include "tuner/pagmo_search.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/generic.hpp>

#include "base/input_error.h"
#include "core/random.h"

namespace twbmr {
namespace {

// The stage's cost as a pagmo problem: every fitness call is the searcher's.
struct StageProblem {
  Searcher* searcher = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& z) const { return {searcher->Cost(z)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {searcher->space().Lower(), searcher->space().Upper()};
  }
};

// A generation evaluated as one batch (methods that take a bfe).
struct SearcherBfe {
  Searcher* searcher = nullptr;
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    const std::size_t n = p.get_nx();
    std::vector<std::vector<double>> points;
    for (std::size_t i = 0; i < dvs.size(); i += n) points.emplace_back(dvs.begin() + i, dvs.begin() + i + n);
    return searcher->Costs(points);
  }
};

// The generator of this run's seeds (pagmo takes 32-bit ones).
unsigned NextSeed(SplitMix64* rng) { return static_cast<unsigned>(rng->Next() >> 32); }

// Generations per call of evolve; the method keeps its state between calls
// (pagmo's memory), so that stagnation can be watched between them.
constexpr unsigned kChunk = 10;
// Chunks without a better best before a restart.
constexpr int kPatience = 3;

pagmo::algorithm MakeAlgorithm(const OptimizerSpec& spec, unsigned seed, Searcher* searcher) {
  const double sigma = spec.sigma;
  if (spec.algorithm == "cmaes") {
    return pagmo::algorithm(pagmo::cmaes(kChunk, -1, -1, -1, -1, sigma, 1e-6, 1e-6, true, true, seed));
  }
  if (spec.algorithm == "xnes") return pagmo::algorithm(pagmo::xnes(kChunk, -1, -1, -1, sigma, 1e-6, 1e-6, true, true, seed));
  if (spec.algorithm == "sade") return pagmo::algorithm(pagmo::sade(kChunk, 2u, 1u, 1e-6, 1e-6, true, seed));
  if (spec.algorithm == "de1220") {
    return pagmo::algorithm(pagmo::de1220(kChunk, pagmo::de1220_statics<void>::allowed_variants, 1u, 1e-6, 1e-6, true, seed));
  }
  pagmo::pso_gen pso(kChunk, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed);
  pso.set_bfe(pagmo::bfe(SearcherBfe{searcher}));
  return pagmo::algorithm(pso);
}

// A population of lambda: the first restart gathered around the searcher's
// best point (sigma of each range), later ones spread over the whole box.
pagmo::population InitialPopulation(const pagmo::problem& prob, Searcher* searcher, int lambda, int restart, double sigma,
                                    SplitMix64* rng) {
  const SearchSpace& space = searcher->space();
  const std::vector<double> lo = space.Lower(), hi = space.Upper();
  std::vector<std::vector<double>> points;
  for (int i = 0; i < lambda; ++i) {
    std::vector<double> z(lo.size());
    for (std::size_t j = 0; j < z.size(); ++j) {
      const double u = rng->Uniform();
      const double centre = searcher->result().z_best[j];
      z[j] = restart == 0 ? std::clamp(centre + sigma * (hi[j] - lo[j]) * (2 * u - 1), lo[j], hi[j])
                          : lo[j] + u * (hi[j] - lo[j]);
    }
    if (restart == 0 && i == 0) z = searcher->result().z_best;
    points.push_back(std::move(z));
  }
  // One batch for the whole initial population.
  const std::vector<double> costs = searcher->Costs(points);
  pagmo::population pop(prob, 0u, NextSeed(rng));
  for (std::size_t i = 0; i < points.size(); ++i) pop.push_back(points[i], {costs[i]});
  return pop;
}

}  // namespace

bool IsPagmoAlgorithm(const std::string& name) {
  return name == "cmaes" || name == "xnes" || name == "sade" || name == "de1220" || name == "pso_gen";
}

int DefaultPopulation(const std::string& algorithm, int n) {
  if (algorithm == "cmaes" || algorithm == "xnes") return std::max(5, 4 + static_cast<int>(3 * std::log(n)));
  if (algorithm == "pso_gen") return std::max(8, 2 * n);
  return std::max(8, 5 * n);  // differential evolution
}

void CheckPagmoOptimizer(const OptimizerSpec& spec, const SearchSpace& space) {
  const int minimum = spec.algorithm == "pso_gen" ? 2 : spec.algorithm == "cmaes" || spec.algorithm == "xnes" ? 5 : 7;
  const int lambda = spec.population > 0 ? spec.population : DefaultPopulation(spec.algorithm, space.dimension());
  if (lambda < minimum) {
    throw InputError(fmt::format("{}: population: {} needs at least {} individuals, got {}", spec.where, spec.algorithm,
                                 minimum, lambda));
  }
  if (spec.max_evals < lambda) {
    throw InputError(fmt::format("{}: max_evals: {} is less than one population of {} ({})", spec.where, spec.max_evals,
                                 spec.algorithm, lambda));
  }
}

std::string RunPagmo(const OptimizerSpec& spec, unsigned long seed, Searcher* searcher) {
  SplitMix64 rng(seed);
  const pagmo::problem prob(StageProblem{searcher});
  int lambda = spec.population > 0 ? spec.population : DefaultPopulation(spec.algorithm, searcher->space().dimension());
  int restarts = 0;
  try {
    for (;; ++restarts) {
      pagmo::population pop = InitialPopulation(prob, searcher, lambda, restarts, spec.sigma, &rng);
      pagmo::algorithm algorithm = MakeAlgorithm(spec, NextSeed(&rng), searcher);
      // Evolve until the method converges (it returns early on its
      // tolerances) or stagnates; the budget ends it (BudgetSpent).
      double best = pop.champion_f()[0];
      for (int idle = 0; idle < kPatience;) {
        const long before = searcher->Spent();
        pop = algorithm.evolve(pop);
        if (searcher->Spent() - before < static_cast<long>(kChunk)) break;  // converged
        const double now = pop.champion_f()[0];
        idle = now < best ? 0 : idle + 1;
        best = std::min(best, now);
      }
      // Restart; IPOP doubles CMA-ES's population.
      if (spec.algorithm == "cmaes") lambda *= 2;
    }
  } catch (const BudgetSpent&) {
    return restarts == 0 ? "BUDGET_SPENT" : fmt::format("BUDGET_SPENT after {} restarts", restarts);
  }
}

}  // namespace twbmr
