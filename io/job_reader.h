// Reads job and gain files strictly: defaults <- file, unknown keys rejected,
// every error an InputError with file:line:col and key path.
#pragma once

#include <string>

#include "io/gain_file.h"
#include "io/job.h"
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
// Every cutoff below the Nyquist rate 1/(2 Ts) of the options' Ts.
void RequireBelowNyquist(MapReader& r, const ControllerOptions& c);
ActuatorModel ReadActuator(MapReader r);
// A cost: `scenarios: [names]`, `terms: {metric: weight}`,
// `requirements: {metric: {max, weight}}`, `combine: sum|worst`, `weights`.
CostSpec ReadCost(MapReader r, const Job& job);
TuningSpec ReadTuning(MapReader r, const Job& job);
// A stage's `free:` mapping: gain (or boundary_layer, eps, lowpass.<channel>)
// -> {lower, upper, scale}; a cutoff's bounds below the Nyquist rate of Ts.
std::vector<GainBound> ReadFree(MapReader free, double Ts);
// A stage's (or a strategy's) `hold:`: gains and the values they are set to.
std::vector<GainHold> ReadHold(MapReader hold);

// The job's scenarios named by a cost, in its order.
std::vector<Scenario> ResolveScenarios(const Job& job, const CostSpec& cost);

}  // namespace twbmr
