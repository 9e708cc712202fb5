// Reads job and gain files strictly: defaults <- file, unknown keys rejected,
// every error an InputError with file:line:col and key path.
#pragma once

#include <string>

#include "tuner/job.h"
#include "tuner/yaml_reader.h"

namespace twbmr {

Job LoadJob(const std::string& path);

// A gain set file (SPEC §8): a top-level `gains:` mapping of all 13 names;
// other top-level keys are allowed beside it.
Gains LoadGainsFile(const std::string& path);

// Building blocks, reused by the tuning and identification sections.
PlantParams ReadPlant(MapReader r, PlantParams base);
ControllerOptions ReadController(MapReader r, ControllerOptions base);
Gains ReadGains(MapReader r);
Scenario ReadScenario(MapReader r, const PlantParams& nominal, const ControllerOptions& controller);

}  // namespace twbmr
