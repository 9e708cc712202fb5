// `import twbmr`: what a notebook needs of twbmr, through the same readers,
// simulator, costs and identifier as the command line, so that a value seen
// in Python is the value the CLI prints. The GIL is released while the C++
// side computes.
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/exceptions.h>

#include "base/input_error.h"
#include "identify/identifier.h"
#include "io/atomic_file.h"
#include "io/deployed_controller.h"
#include "io/job_reader.h"
#include "io/job_selection.h"
#include "io/log_csv.h"
#include "io/run_csv.h"
#include "objectives/metrics.h"
#include "objectives/objective.h"
#include "python/gain_set.h"
#include "python/yaml_from_python.h"

namespace py = pybind11;

namespace twbmr::python {
namespace {

// A run as Python sees it: the CSV's columns as numpy arrays.
struct Run {
  std::string scenario;
  std::string outcome;
  double t_end = 0;
  std::vector<std::vector<double>> columns;  // kRunCsvNames order
  py::dict metrics;
};

// The job with the set's controller options applied, as `--gains FILE`
// applies a gain file's; the job's own gains when gains is None.
Gains ApplyGains(const py::handle& gains, Job* job) {
  if (gains.is_none()) {
    if (!job->gains) throw InputError(job->file + ": gains: missing; give them in the job or as gains=");
    return *job->gains;
  }
  const GainFile set = GainFileFrom(gains);
  if (set.HasOptions()) ApplyGainFileOptions(set, job);
  return set.gains;
}

const Scenario& ScenarioOf(const Job& job, const py::handle& name) {
  return SelectScenario(job, name.is_none() ? std::string() : name.cast<std::string>(), "scenario");
}

Run RunScenario(Job job, const py::handle& gains, const py::handle& scenario) {
  const Gains g = ApplyGains(gains, &job);
  const Scenario sc = ScenarioOf(job, scenario);
  RunSummary summary;
  RunMetrics m;
  std::vector<std::vector<double>> columns(kRunCsvColumns);
  {
    py::gil_scoped_release release;
    const std::vector<Sample> rows = RecordRun(job.plant, g, sc, &summary);
    m = MetricsOfRows(rows, sc, summary);
    for (auto& c : columns) c.reserve(rows.size());
    for (const Sample& s : rows) {
      const std::array<double, kRunCsvColumns> row = RunCsvRow(s);
      for (int i = 0; i < kRunCsvColumns; ++i) columns[i].push_back(row[i]);
    }
  }
  Run r{sc.name, OutcomeName(summary.outcome), summary.t_end, std::move(columns), {}};
  for (const std::string& name : MetricNames()) r.metrics[name.c_str()] = ReportedMetric(m, name);
  return r;
}

// A stage of the job's tuning by name, or a cost written as a dict (the
// keys of a stage's `cost:`).
CostSpec CostOf(const Job& job, const py::handle& stage) {
  if (py::isinstance<py::str>(stage)) return SelectStage(job, stage.cast<std::string>(), "tuning.stages").cost;
  if (!py::isinstance<py::dict>(stage)) throw InputError("cost: stage must be a stage name or a cost mapping (dict)");
  return ReadCost(MapReader(YamlFromPython(stage), "cost", "<python cost mapping>"), job);
}

double StageCost(Job job, const py::handle& stage, const py::handle& gains) {
  const Gains g = ApplyGains(gains, &job);
  const CostSpec spec = CostOf(job, stage);
  const Objective objective(job.plant, spec, ResolveScenarios(job, spec));
  py::gil_scoped_release release;
  return objective.Evaluate(g).cost;
}

py::dict PlantDict(const PlantParams& p) {
  py::dict d;
  for (int i = 0; i < kNumPlantParams; ++i) d[kPlantParamNames[i]] = PlantParamAt(p, i);
  return d;
}

py::dict Identification(const Job& job, const py::handle& log_path) {
  if (!job.identify) throw InputError(job.file + ": identify: missing; the job names nothing to identify");
  IdentifySpec spec = *job.identify;
  if (!log_path.is_none()) spec.log = log_path.cast<std::string>();
  if (spec.log.empty()) throw InputError(job.file + ": identify.log: missing; give it in the job or as log=");
  const LogData log = ReadLog(spec.log, spec.layout);
  IdentifyResult r;
  {
    py::gil_scoped_release release;
    r = Identify(job.plant, spec, log);
  }
  const auto n = static_cast<py::ssize_t>(r.estimates.size());
  py::array_t<double> values(n), stds(n), covariance({n, n}), correlation({n, n});
  std::vector<std::string> names;
  for (py::ssize_t i = 0; i < n; ++i) {
    names.push_back(EstimateName(r.estimates[i].param));
    values.mutable_at(i) = r.estimates[i].value;
    stds.mutable_at(i) = r.estimates[i].std_dev;
    for (py::ssize_t j = 0; j < n; ++j) {
      correlation.mutable_at(i, j) = r.correlation(i, j);
      covariance.mutable_at(i, j) = r.correlation(i, j) * r.estimates[i].std_dev * r.estimates[j].std_dev;
    }
  }
  py::dict d;
  d["names"] = names;
  d["values"] = values;
  d["stds"] = stds;
  d["covariance"] = covariance;
  d["correlation"] = correlation;
  d["plant"] = PlantDict(r.plant);
  d["iterations"] = r.iterations;
  d["termination"] = r.termination;
  d["condition"] = r.condition;
  d["warnings"] = r.warnings;
  return d;
}

void SaveGains(const std::string& path, const py::handle& gains) {
  const GainFile set = GainFileFrom(gains);
  WriteFileAtomically(path, FormatGainFile(set, "Gain set saved by twbmr's Python module."));
}

std::vector<std::string> ScenarioNames(const Job& job) {
  std::vector<std::string> names;
  for (const Scenario& s : job.scenarios) names.push_back(s.name);
  return names;
}

std::vector<std::string> StageNames(const Job& job) {
  std::vector<std::string> names;
  if (job.tuning) {
    for (const StageSpec& s : job.tuning->stages) names.push_back(s.name);
  }
  return names;
}

void BindRun(py::module_& m) {
  py::class_<Run>(m, "Run", "A simulated run: r['alpha'] etc. (the CSV's columns), r.metrics, r.outcome")
      .def("__getitem__",
           [](const Run& r, const std::string& column) {
             const int i = RunCsvColumn(column);
             if (i < 0) throw py::key_error(column);
             return py::array_t<double>(r.columns[i].size(), r.columns[i].data());
           })
      .def_property_readonly("columns", [](const Run&) {
        return std::vector<std::string>(std::begin(kRunCsvNames), std::end(kRunCsvNames));
      })
      .def("keys", [](const Run&) { return std::vector<std::string>(std::begin(kRunCsvNames), std::end(kRunCsvNames)); })
      .def_readonly("scenario", &Run::scenario)
      .def_readonly("outcome", &Run::outcome, "completed, or how the robot fell")
      .def_readonly("t_end", &Run::t_end, "s, when the run ended")
      .def_readonly("metrics", &Run::metrics, "The metrics `twbmr simulate` prints, by name")
      .def("__len__", [](const Run& r) { return r.columns.front().size(); })
      .def("__repr__", [](const Run& r) {
        return fmt::format("<twbmr.Run {}: {} at t = {} s, {} rows>", r.scenario, r.outcome, r.t_end,
                           r.columns.front().size());
      });
}

void BindJob(py::module_& m) {
  py::class_<Job>(m, "Job", "A job file, read and checked as the command line reads it")
      .def_readonly("file", &Job::file)
      .def_property_readonly("scenarios", &ScenarioNames, "Scenario names, in the job's order")
      .def_property_readonly("stages", &StageNames, "Tuning stage names, in the job's order")
      .def_property_readonly("plant", [](const Job& j) { return PlantDict(j.plant); }, "The nominal plant")
      .def_property_readonly("gains", [](const Job& j) -> py::object {
        if (!j.gains) return py::none();
        GainFile f;
        f.path = j.file;
        f.gains = *j.gains;
        return py::cast(f);
      }, "The job's gains as a GainSet, or None")
      .def("__repr__", [](const Job& j) { return "<twbmr.Job " + j.file + ">"; });
}

}  // namespace
}  // namespace twbmr::python

PYBIND11_MODULE(twbmr, m) {
  using namespace twbmr;
  using namespace twbmr::python;
  m.doc() = "twbmr: simulate, cost and identify the hybrid backstepping + FTSMC controller of a two-wheeled robot";
  m.attr("__version__") = TWBMR_VERSION;
  m.attr("GAIN_NAMES") = py::tuple(py::cast(std::vector<std::string>(std::begin(kGainNames), std::end(kGainNames))));
  // The entries of the exported controller's reading[], reference[] and
  // torque[], in order, as its header's NAME_READING_* names them.
  m.attr("READING_NAMES") = py::tuple(py::cast(std::vector<std::string>(std::begin(kStateNames), std::end(kStateNames))));
  m.attr("REFERENCE_NAMES") =
      py::tuple(py::cast(std::vector<std::string>(std::begin(kReferenceNames), std::end(kReferenceNames))));
  m.attr("TORQUE_NAMES") =
      py::tuple(py::cast(std::vector<std::string>(std::begin(kWheelTorqueNames), std::end(kWheelTorqueNames))));
  // Bad input raises InputError with the CLI's message (file:line:col: key).
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NotIdentifiable> not_identifiable(m, "NotIdentifiable", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const YAML::Exception& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const NotIdentifiable& e) {
      PyErr_SetString(not_identifiable.ptr(), e.what());
    }
  });
  BindGainSet(m);
  BindRun(m);
  BindJob(m);
  m.def("load_job", [](const std::string& path, const std::string& plant, const std::string& identified,
                       const std::string& gains) { return LoadJobForGainFile(path, plant, identified, gains); },
        py::arg("path"), py::arg("plant") = "", py::arg("identified") = "", py::arg("gains") = "",
        "Read a job file; plant= and identified= as the CLI's --plant and --identified; gains= a gain file whose "
        "robot (tuned_for:) the job takes where identified= is not given, as the CLI's --gains");
  m.def("load_gains", [](const std::string& path) { return ReadGainFile(path); }, py::arg("path"),
        "Read a gain file (its gains and controller options)");
  m.def("save_gains", &SaveGains, py::arg("path"), py::arg("gains"),
        "Write a gain file that twbmr and YAML readers read back bit for bit");
  m.def("simulate", &RunScenario, py::arg("job"), py::arg("gains") = py::none(), py::arg("scenario") = py::none(),
        "Run one scenario (the named one, else the first) with the gains (default: the job's)");
  m.def("cost", &StageCost, py::arg("job"), py::arg("stage"), py::arg("gains"),
        "The cost of a gain set under a tuning stage (by name) or a cost mapping (dict)");
  m.def("identify", &Identification, py::arg("job"), py::arg("log") = py::none(),
        "Identify the job's free plant parameters: names, values, stds, covariance, correlation, plant");
}
