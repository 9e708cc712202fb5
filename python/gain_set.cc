#include "python/gain_set.h"

#include <array>
#include <string>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "base/input_error.h"
#include "io/job_reader.h"

namespace py = pybind11;

namespace twbmr::python {
namespace {

std::array<double, kNumGains> FromMapping(const py::dict& d) {
  std::array<double, kNumGains> a{};
  std::string missing;
  for (int i = 0; i < kNumGains; ++i) {
    if (d.contains(kGainNames[i])) {
      a[i] = d[kGainNames[i]].cast<double>();
    } else {
      missing += (missing.empty() ? "" : ", ") + std::string(kGainNames[i]);
    }
  }
  if (!missing.empty()) throw InputError("gains: missing " + missing);
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    bool known = false;
    for (const char* name : kGainNames) known = known || key == name;
    if (!known) throw InputError("gains: unknown gain '" + key + "'");
  }
  return a;
}

std::array<double, kNumGains> FromSequence(const py::handle& seq) {
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(seq);
  if (!values || values.ndim() != 1 || values.size() != kNumGains) {
    throw InputError(fmt::format("gains: expected {} numbers ({}), a mapping of them, a GainSet or a gain file",
                                 kNumGains, fmt::join(kGainNames, " ")));
  }
  std::array<double, kNumGains> a{};
  for (int i = 0; i < kNumGains; ++i) a[i] = values.at(i);
  return a;
}

Gains Checked(const std::array<double, kNumGains>& a) {
  const Gains g = Gains::FromArray(a);
  std::string key, problem;
  if (!g.IsValid(&key, &problem)) throw InputError(fmt::format("gains.{}: {}", key, problem));
  return g;
}

GainFile Make(const py::handle& gains, std::optional<double> boundary_layer, std::optional<double> eps) {
  GainFile f = GainFileFrom(gains);
  if (boundary_layer) f.boundary_layer = boundary_layer;
  if (eps) f.eps = eps;
  std::string key, problem;
  if (!f.Options().IsValid(&key, &problem)) throw InputError(key + ": " + problem);
  return f;
}

py::dict ToDict(const GainFile& f) {
  py::dict d;
  const std::array<double, kNumGains> a = f.gains.ToArray();
  for (int i = 0; i < kNumGains; ++i) d[kGainNames[i]] = a[i];
  return d;
}

}  // namespace

GainFile GainFileFrom(const py::handle& gains) {
  if (py::isinstance<GainFile>(gains)) return gains.cast<GainFile>();
  if (py::isinstance<py::str>(gains)) return ReadGainFile(gains.cast<std::string>());
  GainFile f;
  f.path = "<python>";
  f.gains = Checked(py::isinstance<py::dict>(gains) ? FromMapping(gains.cast<py::dict>()) : FromSequence(gains));
  return f;
}

void BindGainSet(py::module_& m) {
  py::class_<GainFile>(m, "GainSet",
                       "The 13 gains and the controller options (boundary_layer, eps) the set goes with.")
      .def(py::init(&Make), py::arg("gains"), py::arg("boundary_layer") = py::none(), py::arg("eps") = py::none(),
           "From a mapping of the 13 names, 13 numbers in GAIN_NAMES order, a GainSet or a gain file path.")
      .def("__getitem__",
           [](const GainFile& f, const std::string& name) {
             const std::array<double, kNumGains> a = f.gains.ToArray();
             for (int i = 0; i < kNumGains; ++i) {
               if (name == kGainNames[i]) return a[i];
             }
             throw py::key_error(name);
           })
      .def("__len__", [](const GainFile&) { return kNumGains; })
      .def("keys", [](const GainFile&) { return std::vector<std::string>(std::begin(kGainNames), std::end(kGainNames)); })
      .def("to_dict", &ToDict, "The 13 gains as a dict")
      .def_property_readonly("array", [](const GainFile& f) {
        const std::array<double, kNumGains> a = f.gains.ToArray();
        return py::array_t<double>(kNumGains, a.data());
      }, "The 13 gains as a numpy array, in GAIN_NAMES order")
      .def_readonly("boundary_layer", &GainFile::boundary_layer, "The set's boundary layer, or None (the job's)")
      .def_readonly("eps", &GainFile::eps, "The set's eps, or None (the job's)")
      .def_readonly("path", &GainFile::path, "The file it was read from, if any")
      .def("__repr__", [](const GainFile& f) {
        return fmt::format("GainSet({}, boundary_layer={}, eps={})", py::repr(ToDict(f)).cast<std::string>(),
                           f.boundary_layer ? fmt::format("{}", *f.boundary_layer) : "None",
                           f.eps ? fmt::format("{}", *f.eps) : "None");
      });
}

}  // namespace twbmr::python
