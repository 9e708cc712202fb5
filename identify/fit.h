// One fit of the robot's continuous parameters at a given latency: the log
// already aligned (AlignReadings). Identify profiles the latency over it.
#pragma once

#include "identify/identifier.h"

namespace twbmr {

// statistics: also the covariance, the identifiability check and the
// residuals' summary; without, only the solve (a latency candidate's cost).
IdentifyResult FitAtDelay(const PlantParams& nominal, const IdentifySpec& spec, const LogData& aligned, bool progress,
                          bool statistics = true);

// The spec with its free parameters started from a fit's estimates, just
// off their bounds (a start on a bound can stall there).
IdentifySpec StartedFrom(const IdentifySpec& spec, const IdentifyResult& fit);

}  // namespace twbmr
