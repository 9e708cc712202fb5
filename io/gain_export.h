// A tuned controller's parameters written where it runs (`twbmr export`): a
// ROS 2 parameter file, the same parameters as JSON, or a C++ header of
// constants for firmware (io/c_controller.h writes the whole controller).
// Every number is written as shortest round-trip digits, so that each reads
// back to the very double the gain file holds.
#pragma once

#include <string>

#include "io/deployed_controller.h"

namespace twbmr {

enum class ExportFormat { kRos2, kJson, kCpp };

// ros2, json or cpp; false for anything else.
bool ParseExportFormat(const std::string& text, ExportFormat* out);

// "" when name can be a ROS 2 node name and a C++ namespace: an identifier
// [A-Za-z_][A-Za-z0-9_]* that is no C++ keyword, not `std` or `posix`, no
// name the compiler predefines (`linux`, `unix`), and no reserved name (one
// with `__` in it or starting `_` and a capital letter). Else why not.
std::string ExportNameProblem(const std::string& name);

// ros2: `name: {ros__parameters: {...}}`; json: the same tree as JSON;
// cpp: `namespace name { struct Gains { static constexpr double kx = ...; ... }; ... }`:
// every constant inside a struct, so that `using namespace name;` cannot
// clash with the C library (its gamma(), say). No string of a file or a job
// reaches the header but through a C++ string literal (kProvenance) or a
// comment with every control character replaced.
std::string FormatExport(const DeployedController& c, ExportFormat format, const std::string& name);

}  // namespace twbmr
