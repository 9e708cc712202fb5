// A synthetic identification log: a closed-loop run of a scenario (whose
// true plant may differ from the nominal one, and whose torques may carry a
// known excitation) with seeded Gaussian sensor noise on the states. The
// torques are logged exactly as applied. The controller sees the true state:
// the noise models the logging sensors only.
#pragma once

#include "core/gains.h"
#include "core/scenario.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

// Fails with an InputError when the run falls (a log of a fall is useless).
LogData MakeSyntheticLog(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const LogSpec& spec);

}  // namespace twbmr
