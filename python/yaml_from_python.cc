#include "python/yaml_from_python.h"

#include <string>

#include "base/input_error.h"

namespace py = pybind11;

namespace twbmr::python {

YAML::Node YamlFromPython(const py::handle& value) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  const auto object = py::reinterpret_borrow<py::object>(value);
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(py::int_(object)).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(py::repr(py::float_(object)).cast<std::string>());
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& item : value.cast<py::dict>()) map[py::str(item.first).cast<std::string>()] = YamlFromPython(item.second);
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& item : value) seq.push_back(YamlFromPython(item));
    return seq;
  }
  throw InputError("cannot read a " + py::type::of(value).attr("__name__").cast<std::string>() + " as YAML");
}

}  // namespace twbmr::python
