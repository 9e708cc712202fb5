// Reads the `identify:` and `log:` sections of a job, and the `plant:` of an
// identification result used as the nominal plant of another command.
#pragma once

#include <string>

#include "core/plant_params.h"
#include "objectives/identify_spec.h"
#include "io/job.h"
#include "io/yaml_reader.h"

namespace twbmr {

// job_file locates the log (a relative path is relative to the job file).
IdentifySpec ReadIdentify(MapReader r, const PlantParams& nominal, const std::string& job_file);
LogSpec ReadLogSpec(MapReader r);

// The robot an identification result found around its plant: its
// `sensors:` (delay, bias) and `actuator:` (time_constant) blocks replace
// every scenario's, and the job-level defaults, with a warning in
// job->warnings for each key where the job said otherwise.
void ApplyIdentifiedRobot(const std::string& path, Job* job);

// The `plant:` mapping of FILE (an identification result or a job) over base.
PlantParams LoadPlantFile(const std::string& path, const PlantParams& base);

}  // namespace twbmr
