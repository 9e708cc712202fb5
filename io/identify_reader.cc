#include "io/identify_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/identification_file.h"
#include "io/job_reader.h"

namespace twbmr {
namespace {

// Parameters identification may free: not the geometry (D, R) nor gravity,
// which a user measures with a ruler or knows; the biases of the channels the
// fit uses; the actuator's lag, its motor and its gearbox's friction.
constexpr const char* kMayBeFree =
    "m_p c I_A I_B I_C J K L m_w sensors.bias.alpha sensors.bias.v sensors.bias.alpha_dot sensors.bias.beta_dot "
    "actuator.time_constant actuator.motor.stall_torque actuator.motor.no_load_speed actuator.friction.coulomb";

// Where a free parameter starts when its entry gives no `initial`: the job's
// value (the plant's, the motor's datasheet values, the friction it states).
double JobValue(int index, const PlantParams& nominal, const ActuatorModel& actuator) {
  if (index < kNumPlantParams) return PlantParamAt(nominal, index);
  switch (index) {
    case kMotorStall: return actuator.motor.stall_torque;
    case kMotorNoLoad: return actuator.motor.no_load_speed;
    case kFrictionCoulomb: return actuator.friction.coulomb;
    default: return 0.0;
  }
}

// The motor's and the gearbox's parameters act through the torque a wheel
// gets at the speed it turns, which the fit knows only along a simulated
// run, and only for a motor the job has.
void CheckDriveParameter(MapReader& free, const std::string& name, int index, const IdentifySpec& spec,
                         const ActuatorModel& actuator) {
  if (!IsDriveParam(index)) return;
  if (spec.method != IdentifyMethod::kMultipleShooting) {
    free.Fail(name, "is identified with method: multiple_shooting only: the torque a wheel gets depends on its speed "
                    "along the run");
  }
  if (index != kFrictionCoulomb && !actuator.motor.present) {
    free.Fail(name, "needs the job's actuator.motor (its drive, and the datasheet's values as the start)");
  }
}

bool MayBeFree(const std::string& name) {
  for (const char* n : {"m_p", "c", "I_A", "I_B", "I_C", "J", "K", "L", "m_w"}) {
    if (name == n) return true;
  }
  const int i = RobotParamIndex(name);
  return i >= kNumPlantParams;
}

FreeParameter ReadFreeParameter(MapReader r, int index, double nominal) {
  FreeParameter f;
  f.param = index;
  f.initial = nominal;
  const bool initial = r.Read("initial", &f.initial);
  if (!r.Read("lower", &f.lower)) r.FailMissing("lower");
  if (!r.Read("upper", &f.upper)) r.FailMissing("upper");
  // The lag's effect vanishes with all its derivatives at 0: a fit started
  // there cannot move. A lag without a start, or started at 0, starts at a
  // tenth of its upper bound, inside the bounds.
  if (index == kActuatorTau && (!initial || f.initial <= 0)) f.initial = std::clamp(0.1 * f.upper, f.lower, f.upper);
  const bool bias = index >= kBiasAlpha && index < kActuatorTau;
  if (!bias && f.lower < 0) r.Fail("lower", fmt::format("a physical parameter cannot be negative, got {}", f.lower));
  if (!(f.lower < f.upper)) r.Fail("upper", fmt::format("must be above lower ({}), got {}", f.lower, f.upper));
  if (!(f.initial >= f.lower && f.initial <= f.upper)) {
    r.Fail("initial", fmt::format("must lie in [{}, {}], got {}", f.lower, f.upper, f.initial));
  }
  r.Finish();
  return f;
}

LogColumn ReadLogColumn(MapReader& columns, const std::string& signal) {
  LogColumn c;
  c.where = columns.Locate(signal);
  const YAML::Node node = columns.Node(signal);
  if (node.IsScalar()) {
    c.column = node.Scalar();
  } else if (node.IsMap()) {
    MapReader m(node, columns.KeyPath(signal), columns.file());
    if (!m.Read("column", &c.column)) m.FailMissing("column");
    if (m.Read("scale", &c.scale) && !(std::isfinite(c.scale) && c.scale != 0)) {
      m.Fail("scale", fmt::format("must be a finite number other than 0, got {}", c.scale));
    }
    if (m.Read("offset", &c.offset) && !std::isfinite(c.offset)) {
      m.Fail("offset", fmt::format("must be a finite number, got {}", c.offset));
    }
    m.Finish();
  } else {
    columns.Fail(signal, "expected a column name or {column: NAME, scale: S, offset: O}, got " + Describe(node));
  }
  if (c.column.empty()) columns.Fail(signal, "expected a column name, got an empty one");
  return c;
}

// `columns:` names the log's column of each signal; those not named are not
// read. Every signal a fit needs must be named, each column at most once.
LogLayout ReadLogLayout(MapReader columns) {
  LogLayout layout;
  layout.where = Where(columns.file(), columns.node()) + ": " + columns.path();
  std::vector<std::string> keys = columns.Keys();
  for (const std::string& key : keys) {
    int signal = -1;
    for (int i = 0; i < kNumLogSignals; ++i) {
      if (key == kLogSignalNames[i]) signal = i;
    }
    if (signal < 0) continue;  // Finish names it as unknown
    layout.columns[signal] = ReadLogColumn(columns, key);
    for (int i = 0; i < kNumLogSignals; ++i) {
      if (i != signal && layout.columns[i].column == layout.columns[signal].column) {
        columns.Fail(key, fmt::format("column '{}' is already {}'s: a column is one signal", layout.columns[i].column,
                                      kLogSignalNames[i]));
      }
    }
  }
  for (int i = 0; i < kNumLogSignals; ++i) {
    columns.Has(kLogSignalNames[i]);  // the keys this place reads, for Finish's message
  }
  columns.Finish();
  for (int i = 0; i < kNumLogSignals; ++i) {
    if (kLogSignalRequired[i] && layout.columns[i].column.empty()) {
      columns.FailMissing(kLogSignalNames[i]);
    }
  }
  return layout;
}

NoiseLevels ReadNoise(MapReader r, bool allow_zero) {
  NoiseLevels n;
  for (int i = 0; i < kNumLogChannels; ++i) {
    if (!r.Read(kLogChannelNames[i], &n.sigma[i])) continue;
    if (allow_zero) {
      RequireNonNegative(r, kLogChannelNames[i], n.sigma[i]);
    } else {
      RequirePositive(r, kLogChannelNames[i], n.sigma[i]);
    }
  }
  r.Finish();
  return n;
}

void ReadLoss(MapReader r, IdentifySpec* spec) {
  std::string type = "none";
  r.Read("type", &type);
  if (type == "none") {
    spec->loss = LossType::kNone;
  } else if (type == "huber") {
    spec->loss = LossType::kHuber;
  } else if (type == "cauchy") {
    spec->loss = LossType::kCauchy;
  } else {
    r.Fail("type", "expected none, huber or cauchy, got '" + type + "'");
  }
  if (r.Read("scale", &spec->loss_scale)) RequirePositive(r, "scale", spec->loss_scale);
  r.Finish();
}

}  // namespace

namespace {

// identify.consider: {NAME: {std: S}} or {NAME: {relative: {std: S}}} for
// plant parameters the fit holds fixed.
std::vector<ConsideredParameter> ReadConsider(MapReader r, const PlantParams& nominal, const std::vector<FreeParameter>& free) {
  std::vector<ConsideredParameter> out;
  for (const std::string& name : r.Keys()) {
    const int index = PlantParamIndex(name);
    if (index < 0) r.Fail(name, "expected a plant parameter held fixed (I_A, I_C, K, ...)");
    if (std::any_of(free.begin(), free.end(), [&](const FreeParameter& f) { return f.param == index; })) {
      r.Fail(name, "is free: a considered parameter is one the fit holds fixed");
    }
    MapReader e = r.Map(name);
    ConsideredParameter c{index, 0};
    if (e.Has("relative")) {
      MapReader rel = e.Map("relative");
      if (!rel.Read("std", &c.std_dev)) rel.FailMissing("std");
      RequirePositive(rel, "std", c.std_dev);
      rel.Finish();
      c.std_dev *= std::abs(PlantParamAt(nominal, index));
      if (!(c.std_dev > 0)) e.Fail("relative", fmt::format("{} is 0 in the plant: give an absolute std", name));
    } else {
      if (!e.Read("std", &c.std_dev)) e.FailMissing("std");
      RequirePositive(e, "std", c.std_dev);
    }
    e.Finish();
    out.push_back(c);
  }
  r.Finish();
  std::sort(out.begin(), out.end(), [](const ConsideredParameter& a, const ConsideredParameter& b) { return a.param < b.param; });
  return out;
}

}  // namespace

IdentifySpec ReadIdentify(MapReader r, const PlantParams& nominal, const ActuatorModel& actuator,
                          const std::string& job_file) {
  IdentifySpec spec;
  spec.motor = actuator.motor;
  spec.friction = actuator.friction;
  if (r.Read("log", &spec.log) && !spec.log.empty()) {
    const std::filesystem::path log(spec.log);
    if (log.is_relative()) spec.log = (std::filesystem::path(job_file).parent_path() / log).string();
  }
  std::string method = "equation_error";
  r.Read("method", &method);
  if (method == "equation_error") {
    spec.method = IdentifyMethod::kEquationError;
  } else if (method == "multiple_shooting") {
    spec.method = IdentifyMethod::kMultipleShooting;
  } else {
    r.Fail("method", "expected equation_error or multiple_shooting, got '" + method + "'");
  }
  if (r.Has("columns")) spec.layout = ReadLogLayout(r.Map("columns"));
  if (r.Read("max_gap", &spec.layout.max_gap) && !(spec.layout.max_gap >= 1.5)) {
    r.Fail("max_gap", fmt::format("must be at least 1.5 median sample periods, got {}", spec.layout.max_gap));
  }
  if (r.Has("latency")) {
    MapReader latency = r.Map("latency");
    spec.latency_where = latency.Locate("max");
    if (!latency.Read("max", &spec.latency_max)) latency.FailMissing("max");
    if (spec.latency_max < 0 || spec.latency_max > 100) {
      latency.Fail("max", fmt::format("must be a whole number of samples from 0 to 100, got {}", spec.latency_max));
    }
    latency.Finish();
  }
  if (!r.Has("free")) r.FailMissing("free");
  MapReader free = r.Map("free");
  const std::vector<std::string> names = free.Keys();
  if (names.empty()) r.Fail("free", "names no parameter to identify");
  for (const std::string& name : names) {
    if (!MayBeFree(name)) free.Fail(name, std::string("cannot be identified: expected one of ") + kMayBeFree);
    const int index = RobotParamIndex(name);
    CheckDriveParameter(free, name, index, spec, actuator);
    spec.free.push_back(ReadFreeParameter(free.Map(name), index, JobValue(index, nominal, actuator)));
  }
  free.Finish();
  // In the order of RobotParam, the order of the tangent space of the
  // parameter block.
  std::sort(spec.free.begin(), spec.free.end(), [](const FreeParameter& a, const FreeParameter& b) { return a.param < b.param; });
  if (r.Has("consider")) spec.consider = ReadConsider(r.Map("consider"), nominal, spec.free);
  if (r.Has("noise")) spec.noise = ReadNoise(r.Map("noise"), false);
  if (r.Has("loss")) ReadLoss(r.Map("loss"), &spec);
  if (r.Read("window", &spec.window) && (spec.window < 5 || spec.window % 2 == 0)) {
    r.Fail("window", fmt::format("must be an odd number of samples >= 5, got {}", spec.window));
  }
  if (r.Read("order", &spec.order) && (spec.order < 2 || spec.order >= spec.window - 1)) {
    r.Fail("order", fmt::format("must be >= 2 and below window - 1 ({}), got {}", spec.window - 1, spec.order));
  }
  if (r.Read("segment", &spec.segment)) RequirePositive(r, "segment", spec.segment);
  if (r.Read("max_iterations", &spec.max_iterations) && spec.max_iterations < 1) {
    r.Fail("max_iterations", fmt::format("must be >= 1, got {}", spec.max_iterations));
  }
  r.Finish();
  return spec;
}

LogSpec ReadLogSpec(MapReader r) {
  LogSpec spec;
  r.Read("scenario", &spec.scenario);
  int seed = 1;
  if (r.Read("seed", &seed)) {
    if (seed < 0) r.Fail("seed", fmt::format("must be >= 0, got {}", seed));
    spec.seed = static_cast<unsigned long>(seed);
  }
  if (r.Has("noise")) {
    spec.noise = ReadNoise(r.Map("noise"), true);
    spec.noise_given = true;
  }
  if (r.Read("jitter", &spec.jitter)) RequireNonNegative(r, "jitter", spec.jitter);
  if (r.Has("outliers")) {
    MapReader o = r.Map("outliers");
    if (o.Read("fraction", &spec.outlier_fraction) && (spec.outlier_fraction < 0 || spec.outlier_fraction > 1)) {
      o.Fail("fraction", fmt::format("must lie in [0, 1], got {}", spec.outlier_fraction));
    }
    if (o.Read("size", &spec.outlier_size)) RequirePositive(o, "size", spec.outlier_size);
    o.Finish();
  }
  r.Finish();
  return spec;
}

namespace {

// Sets every scenario's field (field(sc) returns a reference to it) to the
// identified value, with a warning naming the key, the job's values and the
// scenarios where the job said otherwise.
template <class T, class Field>
void Override(Job* job, const std::string& key, T identified, const std::string& file, Field field) {
  std::vector<std::string> where;
  std::set<T> says;
  for (Scenario& sc : job->scenarios) {
    if (field(sc) != identified) {
      where.push_back(sc.name);
      says.insert(field(sc));
    }
    field(sc) = identified;
  }
  if (where.empty()) return;
  job->warnings.push_back(fmt::format("{}: {}: the job says {} (scenarios {}), {} identified {:.6g}: the identification wins",
                                      job->file, key, fmt::join(says, " or "), fmt::join(where, ", "), file,
                                      static_cast<double>(identified)));
}

// Sets a block of every scenario to the identified one (set(sc) does it and
// says whether the scenario had it already), with a warning naming the
// scenarios where the job said otherwise.
template <class Set>
void OverrideEach(Job* job, const std::string& key, const std::string& file, const std::string& identified, Set set) {
  std::vector<std::string> where;
  for (Scenario& sc : job->scenarios) {
    if (!set(sc)) where.push_back(sc.name);
  }
  if (where.empty()) return;
  job->warnings.push_back(fmt::format("{}: {}: the job says otherwise (scenarios {}), {} identified {}: the identification wins",
                                      job->file, key, fmt::join(where, ", "), file, identified));
}

}  // namespace

void ApplyIdentifiedRobot(const std::string& path, Job* job) { ApplyRobot(ReadIdentifiedRobot(path), path, job); }

void ApplyRobot(const IdentifiedRobot& robot, const std::string& path, Job* job) {
  job->identified_robot = robot;
  if (robot.delay) {
    Override(job, "sensors.delay", *robot.delay, path, [](Scenario& sc) -> int& { return sc.sensors.delay; });
    job->sensors.delay = *robot.delay;
    for (Scenario& sc : job->scenarios) sc.sensors.present = true;
  }
  for (int b = 0; b < kNumBiases; ++b) {
    if (!robot.bias[b]) continue;
    const int i = kBiasStateIndex[b];
    Override(job, std::string("sensors.bias.") + kBiasChannelNames[b], *robot.bias[b], path,
             [i](Scenario& sc) -> double& { return sc.sensors.bias[i]; });
    job->sensors.bias[i] = *robot.bias[b];
    for (Scenario& sc : job->scenarios) sc.sensors.present = true;
  }
  if (robot.time_constant) {
    Override(job, "actuator.time_constant", *robot.time_constant, path,
             [](Scenario& sc) -> double& { return sc.actuator.time_constant; });
    job->actuator.time_constant = *robot.time_constant;
  }
  if (robot.torque_limit) {
    // A scenario without a limit (an empty optional) is said as 0.
    Override(job, "controller.torque_limit", *robot.torque_limit, path,
             [](Scenario& sc) -> double& {
               if (!sc.controller.torque_limit) sc.controller.torque_limit = 0.0;
               return *sc.controller.torque_limit;
             });
    job->controller.torque_limit = *robot.torque_limit;
  }
  if (robot.motor) {
    const MotorModel& m = *robot.motor;
    OverrideEach(job, "actuator.motor", path,
                 fmt::format("stall_torque {:.6g} N m, no_load_speed {:.6g} rad/s", m.stall_torque, m.no_load_speed),
                 [&](Scenario& sc) {
                   const MotorModel& was = sc.actuator.motor;
                   const bool same = was.present && was.stall_torque == m.stall_torque && was.no_load_speed == m.no_load_speed &&
                                     was.drive == m.drive;
                   sc.actuator.motor = m;
                   return same;
                 });
    job->actuator.motor = m;
  }
  if (robot.friction) {
    const FrictionModel& f = *robot.friction;
    OverrideEach(job, "actuator.friction", path, fmt::format("coulomb {:.6g} N m", f.coulomb), [&](Scenario& sc) {
      const bool same = sc.actuator.friction.coulomb == f.coulomb && sc.actuator.friction.smoothing == f.smoothing;
      sc.actuator.friction = f;
      return same;
    });
    job->actuator.friction = f;
  }
}

}  // namespace twbmr
