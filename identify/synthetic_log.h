// A synthetic identification log: a closed-loop run of a scenario (whose
// true plant may differ from the nominal one, and whose torques may carry a
// known excitation), logged as a robot logs it: the commanded torques, and
// the readings its sensors handed the controller (docs/model.md §10: noise,
// bias, delay) where the scenario has sensors, else the true state with
// seeded Gaussian noise of logging sensors of their own. With log.jitter the
// sample clock jitters.
#pragma once

#include "core/gains.h"
#include "core/scenario.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

// Fails with an InputError when the run falls (a log of a fall is useless).
LogData MakeSyntheticLog(const PlantParams& nominal, const Gains& gains, const Scenario& sc, const LogSpec& spec);

}  // namespace twbmr
