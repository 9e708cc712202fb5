// Python values as a YAML node, so that a cost written as a dict in a
// notebook goes through the same strict reader as a job's `cost:`.
#pragma once

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

namespace twbmr::python {

// dict -> mapping, list/tuple -> sequence, None -> null, bool, int, float
// (its repr: shortest round-trip, so the reader gets the same double), str.
YAML::Node YamlFromPython(const pybind11::handle& value);

}  // namespace twbmr::python
