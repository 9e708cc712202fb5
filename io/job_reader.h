// Reads job and gain files strictly: defaults <- file, unknown keys rejected,
// every error an InputError with file:line:col and key path.
#pragma once

#include <string>

#include "io/gain_file.h"
#include "job/job.h"
#include "io/tuning_reader.h"
#include "io/yaml_reader.h"

namespace twbmr {

// plant_file, when given, is a file with a `plant:` mapping (an identification
// result) that replaces the job's nominal plant. identified_file does that
// too and becomes the job's `uncertainty.identified` distribution (with the
// job's scale, else 1).
Job LoadJob(const std::string& path, const std::string& plant_file = "", const std::string& identified_file = "");

// Building blocks, reused by the tuning and identification sections.
PlantParams ReadPlant(MapReader r, PlantParams base);
ControllerOptions ReadController(MapReader r, ControllerOptions base);
Gains ReadGains(MapReader r);
Scenario ReadScenario(MapReader r, const PlantParams& nominal, const ControllerOptions& controller,
                      const SensorModel& sensors);
SensorModel ReadSensors(MapReader r);
// controller.lowpass: a cutoff > 0 (Hz) per named state channel.
LowpassCutoffs ReadLowpass(MapReader r);
// Fails at the key ControllerOptions::IsValid names (a cutoff at the Ts that
// made it too high where the mapping does not name the cutoff).
void RequireValid(MapReader& r, const ControllerOptions& c);
// actuator.motor and actuator.friction (docs/model.md §13).
MotorModel ReadMotor(MapReader r);
FrictionModel ReadFriction(MapReader r);
ActuatorModel ReadActuator(MapReader r);
}  // namespace twbmr
