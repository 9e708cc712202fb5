// A tuned controller written where it runs (`twbmr export`): a ROS 2
// parameter file, the same parameters as JSON, or a C++ header for firmware.
// Every number is written as shortest round-trip digits, so that each reads
// back to the very double the gain file holds.
#pragma once

#include <string>

#include "core/controller.h"
#include "core/plant_params.h"
#include "io/gain_file.h"

namespace twbmr {

// What a deployed controller needs: the gains, its options, its model.
struct DeployedController {
  GainFile set;                   // the gains and where they came from
  ControllerOptions controller;   // the job's, with the set's options applied
  PlantParams plant;              // the controller's nominal model
  std::string job_file, job_hash; // the job the options came from, hashed now
};

enum class ExportFormat { kRos2, kJson, kCpp };

// ros2, json or cpp; false for anything else.
bool ParseExportFormat(const std::string& text, ExportFormat* out);

// A ROS 2 node or parameter name, a C++ identifier: [A-Za-z_][A-Za-z0-9_]*.
bool IsExportName(const std::string& name);

// ros2: `name: {ros__parameters: {...}}`; json: the same tree as JSON;
// cpp: `namespace name { constexpr double kx = ...; ... }`.
std::string FormatExport(const DeployedController& c, ExportFormat format, const std::string& name);

}  // namespace twbmr
