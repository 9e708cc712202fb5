#include "io/job_reader.h"

#include <array>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/simulator.h"
#include "io/file_hash.h"
#include "io/identification_file.h"
#include "io/identify_reader.h"
#include "io/uncertainty_reader.h"

namespace twbmr {
namespace {

ControllerType ReadControllerType(MapReader& r, ControllerType base) {
  std::string type;
  if (!r.Read("type", &type)) return base;
  ControllerType t{};
  if (ParseControllerType(type, &t)) return t;
  r.Fail("type", "expected ftsmc or hsmc, got '" + type + "'");
}

Reference ReadReference(MapReader r) {
  Reference ref;
  std::string type = "hold";
  r.Read("type", &type);
  if (type == "hold") {
    ref.type = ReferenceType::kHold;
    r.Read("x", &ref.x0);
    r.Read("y", &ref.y0);
    r.Read("beta", &ref.heading);
  } else if (type == "line" || type == "circle") {
    ref.type = type == "line" ? ReferenceType::kLine : ReferenceType::kCircle;
    r.Read("v", &ref.v);
    r.Read("heading", &ref.heading);
    r.Read("x0", &ref.x0);
    r.Read("y0", &ref.y0);
    if (ref.type == ReferenceType::kCircle) {
      r.Read("radius", &ref.radius);
      if (ref.radius == 0) r.Fail("radius", "must not be 0");
    }
  } else {
    r.Fail("type", "expected hold, line or circle, got '" + type + "'");
  }
  r.Finish();
  return ref;
}

Disturbance ReadDisturbance(MapReader r) {
  Disturbance d;
  std::string channel = "u1";
  r.Read("channel", &channel);
  if (channel == "u1") {
    d.channel = Channel::kU1;
  } else if (channel == "u2") {
    d.channel = Channel::kU2;
  } else {
    r.Fail("channel", "expected u1 or u2, got '" + channel + "'");
  }
  r.Read("amplitude", &d.amplitude);
  r.Read("frequency", &d.frequency);
  r.Read("phase", &d.phase);
  r.Finish();
  return d;
}

Multisine ReadMultisine(MapReader r) {
  Multisine m;
  r.Read("amplitude", &m.amplitude);
  if (r.Read("f_min", &m.f_min)) RequirePositive(r, "f_min", m.f_min);
  if (r.Read("f_max", &m.f_max) && !(m.f_max >= m.f_min)) {
    r.Fail("f_max", fmt::format("must be at least f_min ({} Hz), got {}", m.f_min, m.f_max));
  }
  if (r.Read("components", &m.components) && m.components < 1) {
    r.Fail("components", fmt::format("must be >= 1, got {}", m.components));
  }
  r.Finish();
  return m;
}

Excitation ReadExcitation(MapReader r) {
  Excitation e;
  if (r.Has("u1")) e.u1 = ReadMultisine(r.Map("u1"));
  if (r.Has("u2")) e.u2 = ReadMultisine(r.Map("u2"));
  r.Finish();
  return e;
}

State ReadInitialState(MapReader r) {
  State s = State::Zero();
  for (int i = 0; i < kStateSize; ++i) r.Read(kStateNames[i], &s[i]);
  r.Finish();
  return s;
}

// Per-channel values by state name (x, y, beta, alpha, v, alpha_dot,
// beta_dot); channels not named stay 0.
std::array<double, kStateSize> ReadChannels(MapReader r, bool non_negative) {
  std::array<double, kStateSize> a{};
  for (int i = 0; i < kStateSize; ++i) {
    if (r.Read(kStateNames[i], &a[i]) && non_negative) RequireNonNegative(r, kStateNames[i], a[i]);
  }
  r.Finish();
  return a;
}

// The limits of core/simulator.h, said where the job asks for more.
void RequireBoundedWork(MapReader& r, const Scenario& sc) {
  const ControllerOptions& c = sc.controller;
  const double samples = std::round(sc.duration / c.Ts) + 1;
  const std::string key = r.Has("duration") ? "duration" : r.Has("controller") ? "controller" : "name";
  if (!(samples <= kMaxSamplesPerRun)) {
    r.Fail(key, fmt::format("{} s at Ts = {} s is {:.4g} samples; a run may have at most {:.0f} "
                            "(lengthen Ts or shorten the run)",
                            sc.duration, c.Ts, samples, kMaxSamplesPerRun));
  }
  if (!(samples * c.substeps <= kMaxRk4StepsPerRun)) {
    r.Fail(key, fmt::format("{:.0f} samples x {} substeps is {:.4g} integration steps; a run may have at most {:.0f} "
                            "(fewer substeps or a shorter run)",
                            samples, c.substeps, samples * c.substeps, kMaxRk4StepsPerRun));
  }
}

}  // namespace

SensorModel ReadSensors(MapReader r) {
  SensorModel m;
  m.present = true;
  if (r.Has("noise")) m.noise = ReadChannels(r.Map("noise"), true);
  if (r.Has("bias")) m.bias = ReadChannels(r.Map("bias"), false);
  if (r.Read("delay", &m.delay) && m.delay < 0) r.Fail("delay", fmt::format("must be >= 0 samples, got {}", m.delay));
  r.Read("seed", &m.seed);
  if (r.Has("encoder")) {
    MapReader encoder = r.Map("encoder");
    if (!encoder.Read("counts_per_rev", &m.encoder_counts)) encoder.FailMissing("counts_per_rev");
    if (m.encoder_counts <= 0) encoder.Fail("counts_per_rev", fmt::format("must be > 0 counts, got {}", m.encoder_counts));
    encoder.Finish();
  }
  r.Finish();
  return m;
}

PlantParams ReadPlant(MapReader r, PlantParams p) {
  for (int i = 0; i < kNumPlantParams; ++i) {
    const std::string name = kPlantParamNames[i];
    double* field = PlantParamByName(p, name);
    if (!r.Read(name, field)) continue;
    const bool must_be_positive = name == "D" || name == "L" || name == "R" || name == "m_p" || name == "m_w";
    if (must_be_positive) {
      RequirePositive(r, name, *field);
    } else {
      RequireNonNegative(r, name, *field);
    }
  }
  r.Finish();
  return p;
}

ControllerOptions ReadController(MapReader r, ControllerOptions c) {
  c.type = ReadControllerType(r, c.type);
  r.Read("Ts", &c.Ts);
  r.Read("substeps", &c.substeps);
  r.Read("q1", &c.q1);
  r.Read("p1", &c.p1);
  r.Read("q2", &c.q2);
  r.Read("p2", &c.p2);
  r.Read("eps", &c.eps);
  r.Read("boundary_layer", &c.boundary_layer);
  r.Read("torque_limit", &c.torque_limit);
  if (r.Has("lowpass")) c.lowpass = ReadLowpass(r.Map("lowpass"));
  RequireValid(r, c);
  r.Finish();
  return c;
}

LowpassCutoffs ReadLowpass(MapReader r) {
  LowpassCutoffs f{};
  for (int i = 0; i < kStateSize; ++i) {
    if (r.Read(kStateNames[i], &f[i])) RequirePositive(r, kStateNames[i], f[i]);
  }
  r.Finish();
  return f;
}

void RequireValid(MapReader& r, const ControllerOptions& c) {
  std::string key, problem;
  if (c.IsValid(&key, &problem)) return;
  const std::size_t dot = key.find('.');
  if (dot != std::string::npos) {
    // A cutoff: where this mapping names it, else at the Ts that made it too high.
    const std::string map = key.substr(0, dot), channel = key.substr(dot + 1);
    if (r.Has(map)) {
      MapReader lowpass(r.Node(map), r.KeyPath(map), r.file());
      if (lowpass.Has(channel)) lowpass.Fail(channel, problem);
    }
    r.Fail(r.Has("Ts") ? "Ts" : map, problem);
  }
  // An exponent pair that is out of order, at whichever of the two is written here.
  if (!r.Has(key) && (key == "q1" || key == "q2")) key = key == "q1" ? "p1" : "p2";
  r.Fail(key, problem);
}

MotorModel ReadMotor(MapReader r) {
  MotorModel m;
  m.present = true;
  for (const auto& [name, field] : {std::pair{"stall_torque", &m.stall_torque}, std::pair{"no_load_speed", &m.no_load_speed}}) {
    if (!r.Read(name, field)) r.FailMissing(name);
    RequirePositive(r, name, *field);
  }
  std::string drive = "current";
  if (r.Read("drive", &drive) && drive != "current" && drive != "voltage") {
    r.Fail("drive", "expected current or voltage, got '" + drive + "'");
  }
  m.drive = drive == "voltage" ? MotorDrive::kVoltage : MotorDrive::kCurrent;
  r.Finish();
  return m;
}

FrictionModel ReadFriction(MapReader r) {
  FrictionModel f;
  if (!r.Read("coulomb", &f.coulomb)) r.FailMissing("coulomb");
  RequireNonNegative(r, "coulomb", f.coulomb);
  if (r.Read("smoothing", &f.smoothing)) RequirePositive(r, "smoothing", f.smoothing);
  r.Finish();
  return f;
}

ActuatorModel ReadActuator(MapReader r) {
  ActuatorModel a;
  if (r.Read("time_constant", &a.time_constant)) RequireNonNegative(r, "time_constant", a.time_constant);
  if (r.Has("motor")) a.motor = ReadMotor(r.Map("motor"));
  if (r.Has("friction")) a.friction = ReadFriction(r.Map("friction"));
  r.Finish();
  return a;
}

Gains ReadGains(MapReader r) {
  std::array<double, kNumGains> a{};
  std::vector<std::string> missing;
  for (int i = 0; i < kNumGains; ++i) {
    if (!r.Read(kGainNames[i], &a[i])) missing.push_back(kGainNames[i]);
  }
  std::string key, problem;
  if (!Gains::FromArray(a).IsValid(&key, &problem)) r.Fail(key, problem);
  // A misspelt gain first (its message names the one it resembles), then
  // every missing one in one message.
  r.Finish();
  if (missing.size() == 1) r.FailMissing(missing[0]);
  if (!missing.empty()) {
    throw InputError(fmt::format("{}: {}: missing {} of the 13 gains: {}", Where(r.file(), r.node()), r.path(),
                                 missing.size(), fmt::join(missing, ", ")));
  }
  return Gains::FromArray(a);
}

Scenario ReadScenario(MapReader r, const PlantParams& nominal, const ControllerOptions& controller,
                      const SensorModel& sensors, const ActuatorModel& actuator) {
  Scenario sc;
  sc.plant = nominal;
  sc.controller = controller;
  sc.sensors = sensors;
  sc.actuator = actuator;
  if (!r.Read("name", &sc.name)) r.FailMissing("name");
  if (sc.name.empty()) r.Fail("name", "must not be empty");
  if (r.Has("controller")) sc.controller = ReadController(r.Map("controller"), controller);
  if (r.Read("duration", &sc.duration) && !(sc.duration >= sc.controller.Ts)) {
    r.Fail("duration", fmt::format("must be at least one sample period ({} s), got {}", sc.controller.Ts, sc.duration));
  }
  RequireBoundedWork(r, sc);
  if (r.Has("initial")) sc.initial = ReadInitialState(r.Map("initial"));
  if (r.Has("reference")) sc.reference = ReadReference(r.Map("reference"));
  if (r.Has("disturbance")) sc.disturbance = ReadDisturbance(r.Map("disturbance"));
  if (r.Has("excitation")) sc.excitation = ReadExcitation(r.Map("excitation"));
  if (r.Has("plant")) sc.plant = ReadPlant(r.Map("plant"), nominal);
  if (r.Has("sensors")) sc.sensors = ReadSensors(r.Map("sensors"));
  if (r.Has("actuator")) sc.actuator = ReadActuator(r.Map("actuator"));
  r.Finish();
  return sc;
}

Job LoadJob(const std::string& path, const std::string& plant_file, const std::string& identified_file) {
  Job job;
  job.file = path;
  MapReader root(LoadYamlFile(path), "", path);
  if (root.Has("plant")) job.plant = ReadPlant(root.Map("plant"), job.plant);
  // Before the scenarios: their plants are overrides of this one.
  if (!plant_file.empty()) job.plant = ReadPlantOf(plant_file, job.plant);
  if (!identified_file.empty()) job.plant = ReadPlantOf(identified_file, job.plant);
  if (root.Has("uncertainty")) {
    job.uncertainty = ReadUncertainty(root.Map("uncertainty"), job.plant, path, identified_file, &job.warnings);
  } else if (!identified_file.empty()) {
    job.uncertainty = Uncertainty{};
    job.uncertainty->identified.push_back(ReadIdentifiedDistribution(identified_file, 1.0));
  }
  if (root.Has("controller")) job.controller = ReadController(root.Map("controller"), job.controller);
  if (root.Has("gains")) job.gains = ReadGains(root.Map("gains"));
  // The default of every scenario that has no `sensors:` of its own.
  if (root.Has("sensors")) job.sensors = ReadSensors(root.Map("sensors"));
  // Likewise the motor's lag.
  if (root.Has("actuator")) job.actuator = ReadActuator(root.Map("actuator"));
  // Identifying a robot from its log needs its plant and `identify:` only.
  if (!root.Has("scenarios") && !root.Has("identify")) root.FailMissing("scenarios");
  const YAML::Node list = root.Has("scenarios") ? root.Node("scenarios") : YAML::Node(YAML::NodeType::Sequence);
  if (!list.IsSequence() || (list.size() == 0 && !root.Has("identify"))) {
    root.Fail("scenarios", "expected a non-empty list of scenarios, got " + Describe(list));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader r(list[i], fmt::format("scenarios[{}]", i), path);
    Scenario sc = ReadScenario(r, job.plant, job.controller, job.sensors, job.actuator);
    if (!names.insert(sc.name).second) r.Fail("name", "duplicate scenario name '" + sc.name + "'");
    job.scenarios.push_back(std::move(sc));
  }
  // The robot the log showed: its latency, biases and lag replace the job's
  // guesses before the tuning reads its scenarios.
  if (!identified_file.empty()) {
    ApplyIdentifiedRobot(identified_file, &job);
    job.identified_file = identified_file;
    job.identified_hash = HashFile(identified_file);
  }
  if (root.Has("tuning")) job.tuning = ReadTuning(root.Map("tuning"), job);
  if (root.Has("robustness")) {
    MapReader checked = root.Map("robustness");
    if (checked.Has("terms")) checked.Fail("terms", "robustness checks requirements; cost terms belong to tuning stages");
    job.robustness = ReadCost(checked, job);
  }
  if (root.Has("identify")) {
    job.identify = ReadIdentify(root.Map("identify"), job.plant, job.actuator, path);
    // What is not free is held at the job's values.
    for (int b = 0; b < kNumBiases; ++b) job.identify->bias[b] = job.sensors.bias[kBiasStateIndex[b]];
    job.identify->time_constant = job.actuator.time_constant;
  }
  if (root.Has("log")) {
    job.log = ReadLogSpec(root.Map("log"));
    if (!job.log->scenario.empty() && !job.FindScenario(job.log->scenario)) {
      MapReader(root.Node("log"), "log", path).Fail("scenario", "names no scenario of this job: '" + job.log->scenario + "'");
    }
  }
  root.Finish();
  return job;
}

}  // namespace twbmr
