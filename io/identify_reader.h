// Reads the `identify:` and `log:` sections of a job, and applies the robot
// of an identification result (io/identification_file.h) to a job.
#pragma once

#include <string>

#include "core/plant_params.h"
#include "objectives/identify_spec.h"
#include "job/job.h"
#include "io/yaml_reader.h"

namespace twbmr {

// job_file locates the log (a relative path is relative to the job file).
IdentifySpec ReadIdentify(MapReader r, const PlantParams& nominal, const ActuatorModel& actuator,
                          const std::string& job_file);
LogSpec ReadLogSpec(MapReader r);

// The robot an identification result found around its plant: its
// `sensors:` (delay, bias) and `actuator:` (time_constant) blocks replace
// every scenario's, and the job-level defaults, with a warning in
// job->warnings for each key where the job said otherwise.
void ApplyIdentifiedRobot(const std::string& path, Job* job);
// The same for a robot given as it is (a gain file's tuned_for:); path names
// it in the warnings.
void ApplyRobot(const IdentifiedRobot& robot, const std::string& path, Job* job);

}  // namespace twbmr
