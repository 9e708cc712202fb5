// Reads job and gain files strictly: defaults <- file, unknown keys rejected,
// every error an InputError with file:line:col and key path.
#pragma once

#include <string>

#include "io/job.h"
#include "io/yaml_reader.h"

namespace twbmr {

// plant_file, when given, is a file with a `plant:` mapping (an identification
// result) that replaces the job's nominal plant. identified_file does that
// too and becomes the job's `uncertainty.identified` distribution (with the
// job's scale, else 1).
Job LoadJob(const std::string& path, const std::string& plant_file = "", const std::string& identified_file = "");

// A gain set file (SPEC §8): a top-level `gains:` mapping of all 13 names;
// other top-level keys are allowed beside it.
// With job, the file's `controller:` options (boundary_layer, eps: those
// the set was tuned with) replace the job's and every scenario's.
Gains LoadGainsFile(const std::string& path, Job* job = nullptr);

// Building blocks, reused by the tuning and identification sections.
PlantParams ReadPlant(MapReader r, PlantParams base);
ControllerOptions ReadController(MapReader r, ControllerOptions base);
Gains ReadGains(MapReader r);
Scenario ReadScenario(MapReader r, const PlantParams& nominal, const ControllerOptions& controller,
                      const SensorModel& sensors);
SensorModel ReadSensors(MapReader r);
// A cost: `scenarios: [names]`, `terms: {metric: weight}`,
// `requirements: {metric: {max, weight}}`, `combine: sum|worst`, `weights`.
CostSpec ReadCost(MapReader r, const Job& job);
TuningSpec ReadTuning(MapReader r, const Job& job);

// The job's scenarios named by a cost, in its order.
std::vector<Scenario> ResolveScenarios(const Job& job, const CostSpec& cost);

}  // namespace twbmr
