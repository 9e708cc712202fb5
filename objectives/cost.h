// Cost of a gain set over one or more scenarios: weighted metric terms plus
// requirements in normalised form (ratio <= 1 means met), combined by a
// weighted sum or the worst case. Failed runs get a penalty that still ranks
// them by how long the robot stayed up.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "objectives/metrics.h"

namespace twbmr {

// weight * metric.
struct CostTerm {
  std::string metric;
  double weight = 1;
};

// A bound metric <= max; its ratio metric / max is <= 1 when met. Past 1 it
// adds weight * (ratio - 1): a large weight makes it a hard goal.
struct Requirement {
  std::string metric;
  double max = 1;
  double weight = 100;
  // Over uncertain plants (docs/model.md §11): met when at least this fraction of the
  // samples meet it; a run that falls meets no requirement.
  double probability = 1;
  // A goal is priced like any requirement but its miss is not a failure of
  // the tuning (tune's exit status stays 0): a target no set may reach
  // together with the others.
  bool goal = false;
  // A hard requirement is a constraint of the search, not a weighted
  // penalty: a run that misses it costs kInfeasibleCost plus how far it
  // misses (the ratio's excess over 1), whatever its terms.
  bool hard = false;
};

enum class Combine { kSum, kWorst };

// How a scenario's costs over plant samples become one (docs/model.md §11).
enum class Aggregate { kMean, kWorst, kCvar };

struct CostSpec {
  std::vector<std::string> scenarios;  // names in the job
  std::vector<double> scenario_weights;  // one per scenario (sum); default 1
  std::vector<CostTerm> terms;
  std::vector<Requirement> requirements;
  Combine combine = Combine::kSum;
  Bands bands;
  // A failed run costs failure_penalty * (2 - t_fell / T): always above any
  // run that stays up (keep the penalty above what terms can reach), lower
  // the longer the robot stayed up.
  double failure_penalty = 1e5;
  // Robust costs (docs/model.md §11): each scenario run on plant samples 0 .. samples-1
  // of the job's uncertainty (0: the scenario's own plant, once), its sample
  // costs aggregated before scenarios are combined.
  int samples = 0;
  Aggregate aggregate = Aggregate::kMean;
  double cvar_alpha = 0.2;  // cvar: the mean of the worst ceil(cvar_alpha * samples)
};

// A fallen sample's ratio for a requirement with a probability: far past any
// bound, but finite, so that the p-quantile still ranks gain sets (the fall
// itself is priced by the failure penalty).
inline constexpr double kFallenRequirementRatio = 10;

// Deb's rules in one number, so that every searcher, which only compares
// costs, follows them: a candidate that misses a hard requirement costs at
// least this, above any feasible one (fallen runs cost at most 2
// failure_penalty per scenario), and among infeasible candidates the one
// that misses by less ranks first.
inline constexpr double kInfeasibleCost = 1e9;

// The costs of one scenario's samples as one: mean, worst or CVaR.
double AggregateCosts(const CostSpec& spec, std::vector<double> costs);

// How many of n samples must meet a requirement for the fraction met to
// show a probability p with 95 % confidence: the smallest k whose Wilson
// interval's lower bound is at least p, or all n where none is (fewer than
// about 3.8 p / (1 - p) samples: then every sample must meet it).
int SamplesToMeet(double probability, int n);

// The penalty of the requirements with a probability p < 1 over one
// scenario's samples: weight * (q - 1) where q, the ratio that
// SamplesToMeet(p, n) of the samples meet, exceeds 1. Tuning so holds a
// requirement with the margin its sample count supports, and a set it
// finds met is met when verified on many fresh samples.
double ProbabilisticPenalty(const CostSpec& spec, const std::vector<RunMetrics>& samples);

// Cost of one scenario's metrics (a partial run's metrics give a lower bound).
// Requirements with a probability below 1 are left to ProbabilisticPenalty
// when the cost has samples.
double ScenarioCost(const CostSpec& spec, const RunMetrics& m);

// Ratio metric / max of each requirement.
std::vector<double> RequirementRatios(const CostSpec& spec, const RunMetrics& m);

// The outcome of one cost evaluation, kept in the tuner's history.
struct Evaluation {
  double cost = std::numeric_limits<double>::infinity();
  bool pruned = false;                  // stopped early: cost is a lower bound above the bound given
  Outcome worst = Outcome::kCompleted;  // a failure of any scenario, else completed
  std::string failed_scenario;          // which one failed (empty when none)
  double t_fail = 0;                    // when it fell
  std::vector<RunMetrics> metrics;      // per scenario, in spec order (empty when pruned)
  std::string Describe() const;         // "completed", "pruned", "fell at 0.42 s in balance", ...
  bool StaysUp() const { return !pruned && worst == Outcome::kCompleted; }  // every run completed
};

}  // namespace twbmr
