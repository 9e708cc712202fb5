// A stage re-posed for a trade-off study (twbmr sweep, twbmr bench --search):
// one requirement made hard at a bound, the torque clamped, the budget scaled.
#pragma once

#include <string>

#include "job/job.h"

namespace twbmr {

// Weights of a hard requirement and of the stage's other, softened ones.
inline constexpr double kHardWeight = 1000;
inline constexpr double kSoftWeight = 20;

// metric <= bound becomes hard; the stage's other requirements stay but soft
// (a hard settling bound would pull each point off the front, and without it
// the search trades settling away entirely).
StageSpec WithHardBound(StageSpec stage, const std::string& metric, double bound);

// Settling by `settle` seconds becomes hard; the other requirements (the
// overshoot) stay as they were, so that the search trades them rather than
// swinging the robot past -1 rad to settle early.
StageSpec WithHardSettling(StageSpec stage, double settle);

// Every optimizer's budget (and the screening's) times fraction, at least 10.
StageSpec WithBudgetScaled(StageSpec stage, double fraction);

// Every scenario's per-wheel torque limit set to limit (N m).
void LimitTorque(Job* job, double limit);

}  // namespace twbmr
