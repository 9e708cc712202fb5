// A fit whose residuals stay well above the stated noise: which parameter
// the job holds fixed would explain it, before the units or the noise
// levels are blamed.
#pragma once

#include "identify/identifier.h"

namespace twbmr {

// A channel's RMS residual above this many times its stated noise is a
// misfit worth explaining.
inline constexpr double kMisfitRatio = 1.5;

// How much one plant parameter held fixed would explain.
struct FreeingGain {
  int param = 0;
  double cost = 0;       // the fit's cost with it freed too
  double reduction = 0;  // 1 - cost / the fit's cost
};

// For each plant parameter the job may free (m_p c I_A I_B I_C J K L m_w)
// and holds fixed: a few Gauss-Newton steps from `fit` with it freed as
// well, on the same rows (`aligned`, at the fit's latency). Sorted by
// reduction, largest first. The fits run in parallel, each on one thread.
std::vector<FreeingGain> GainsOfFreeing(const PlantParams& nominal, const IdentifySpec& spec, const LogData& aligned,
                                        const IdentifyResult& fit);

// Adds to fit->warnings, where a channel's residuals exceed kMisfitRatio
// times its noise, the parameters whose freeing explains it ("freeing I_C
// would lower the cost by 41 %"), or, where none does, the units, the noise
// levels and the robot to check.
void WarnAboutMisfit(const PlantParams& nominal, const IdentifySpec& spec, const LogData& aligned, IdentifyResult* fit);

}  // namespace twbmr
