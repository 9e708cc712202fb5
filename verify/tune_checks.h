// What a tuned set leaves a user to know, said aloud at the end of a tune:
// the last stage's requirements as the set meets them in its scenarios' runs
// on the nominal plant, and every free parameter that ended at a bound of
// the last stage that frees it.
#pragma once

#include <string>
#include <vector>

#include "core/gain_set.h"
#include "core/run_metrics.h"
#include "job/tuning_spec.h"

namespace twbmr {

// A free parameter within this fraction of its range (the log range on a log
// scale) of a bound is at that bound.
inline constexpr double kAtBoundFraction = 1e-3;

struct RequirementCheck {
  std::string scenario, metric;
  double value = 0, max = 0;
  bool met = false;  // the run stays up and value <= max
  bool goal = false;  // the requirement is a goal: a miss is said, but is no failure
};

// tune's exit status when the tuned set misses a requirement of its last
// stage on the nominal plant that is not a goal: tuned, but not good enough.
inline constexpr int kExitRequirementMissed = 4;

// Whether the checks miss a requirement that is not a goal.
bool MissesARequirement(const std::vector<RequirementCheck>& requirements);

// Every requirement of `cost` in each of its scenarios (names[i]'s run is metrics[i]).
std::vector<RequirementCheck> CheckRequirements(const CostSpec& cost, const std::vector<std::string>& names,
                                                const std::vector<RunMetrics>& metrics);

struct BoundCheck {
  std::string parameter, stage;
  double value = 0, bound = 0;
  bool upper = false;
};

// The free parameters of `set` at a bound of the last stage that frees them.
std::vector<BoundCheck> ParametersAtBounds(const TuningSpec& tuning, const GainSet& set);

// The table printed after a tune, and the warnings for what it misses.
std::string FormatTuneChecks(const std::vector<RequirementCheck>& requirements, const std::vector<BoundCheck>& bounds);
std::vector<std::string> TuneCheckWarnings(const std::vector<RequirementCheck>& requirements,
                                           const std::vector<BoundCheck>& bounds);

}  // namespace twbmr
