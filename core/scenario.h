// A resolved scenario: everything one run needs besides the gains and the
// controller's nominal model (docs/model.md §4, §6, §9).
#pragma once

#include <string>

#include "core/actuator.h"
#include "core/controller.h"
#include "core/disturbance.h"
#include "core/excitation.h"
#include "core/plant_params.h"
#include "core/reference.h"
#include "core/sample_clock.h"
#include "core/sensors.h"
#include "core/state.h"

namespace twbmr {

struct Scenario {
  std::string name;
  double duration = 10;                      // s
  State initial = State::Zero();             // s(0)
  Reference reference;                       // what the robot should do
  Disturbance disturbance;                   // amplitude 0: none
  Excitation excitation;                     // known torques added to the controller's (identification runs)
  PlantParams plant;                         // the true plant (the nominal one unless overridden)
  ControllerOptions controller;              // the job's options with this scenario's overrides
  SensorModel sensors;                       // what the controller sees (docs/model.md §10); absent: the true state
  ActuatorModel actuator;                    // the motor's lag; 0: ideal
  ClockModel clock;                          // the sample clock's jitter (logs only); 0: the grid k Ts
};

}  // namespace twbmr
