#include "core/lanes.h"

#include <algorithm>

#include <hwy/targets.h>

#include <stdexcept>
#include <string>

#include "base/interrupt.h"
#include "core/lowpass.h"
#include "core/simulator.h"

namespace twbmr {

// The lanes' code, once per instruction set (core/lane_kernel.cc).
#define TWBMR_DECLARE_LANES(ns)                                                                  \
  namespace ns {                                                                                 \
  int LaneWidth();                                                                               \
  void RunLanes(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n, LaneTimeline& timeline, \
                LaneSink* sink, LaneResult* out);                                                \
  }
TWBMR_DECLARE_LANES(lanes_baseline)
#if TWBMR_LANES_AVX2
TWBMR_DECLARE_LANES(lanes_avx2)
#endif
#if TWBMR_LANES_AVX3
TWBMR_DECLARE_LANES(lanes_avx3)
#endif
#undef TWBMR_DECLARE_LANES

namespace {

struct LaneCode {
  const char* name;
  int (*width)();
  void (*run)(const LaneSharedInputs&, const LaneRunInputs*, int, LaneTimeline&, LaneSink*, LaneResult*);
};

// The widest code this processor runs.
const LaneCode& MachineCode() {
  static const LaneCode code = [] {
    const std::int64_t supported = hwy::SupportedTargets();
#if TWBMR_LANES_AVX3
    if (supported & HWY_AVX3) return LaneCode{"AVX-512", lanes_avx3::LaneWidth, lanes_avx3::RunLanes};
#endif
#if TWBMR_LANES_AVX2
    if (supported & HWY_AVX2) return LaneCode{"AVX2", lanes_avx2::LaneWidth, lanes_avx2::RunLanes};
#endif
    (void)supported;
    return LaneCode{"baseline", lanes_baseline::LaneWidth, lanes_baseline::RunLanes};
  }();
  return code;
}

int lanes_setting = 0;  // 0: the machine's width

// The scenario's time line, outside the lanes' code.
class ScenarioTimeline final : public LaneTimeline {
 public:
  explicit ScenarioTimeline(const Scenario& sc) : sc_(sc), clock_(sc.clock) {}
  ReferenceSample Reference(double t) const override { return sc_.reference.Evaluate(t); }
  double Disturbance(double tau) const override { return sc_.disturbance.At(tau); }
  double ExcitationU1(double t) const override { return sc_.excitation.u1.At(t); }
  double ExcitationU2(double t) const override { return sc_.excitation.u2.At(t); }
  double NextOffset() override { return clock_.NextOffset(); }
  void CheckInterrupt() const override { ThrowIfInterrupted(); }

 private:
  const Scenario& sc_;
  SampleClock clock_;
};

LaneRunInputs InputsOf(const LaneRun& run) {
  const Scenario& sc = *run.scenario;
  const ControllerOptions& o = sc.controller;
  LaneRunInputs in{};
  for (int p = 0; p < kNumPlantParams; ++p) in.plant[p] = PlantParamAt(sc.plant, p);
  for (int c = 0; c < kStateSize; ++c) in.initial[c] = sc.initial[c];
  const auto gains = run.gains->ToArray();
  for (int g = 0; g < kNumGains; ++g) in.gains[g] = gains[static_cast<std::size_t>(g)];
  in.r1 = static_cast<double>(o.q1) / o.p1;
  in.r2 = static_cast<double>(o.q2) / o.p2;
  in.c2 = o.type == ControllerType::kHsmc ? 0.0 : run.gains->c2;
  in.c4 = o.type == ControllerType::kHsmc ? 0.0 : run.gains->c4;
  in.eps = o.eps;
  in.boundary_layer = o.boundary_layer;
  in.has_limit = o.torque_limit.has_value();
  in.torque_limit = o.torque_limit.value_or(0.0);
  for (int c = 0; c < kStateSize; ++c) {
    in.lowpass_a[c] = LowpassCoefficient(o.lowpass[static_cast<std::size_t>(c)], o.Ts);
    in.noise[c] = sc.sensors.noise[static_cast<std::size_t>(c)];
    in.bias[c] = sc.sensors.bias[static_cast<std::size_t>(c)];
  }
  in.seed = sc.sensors.seed;
  in.delay = sc.sensors.delay;
  in.time_constant = sc.actuator.time_constant;
  const MotorModel& motor = sc.actuator.motor;
  in.motor = motor.present;
  in.voltage_drive = motor.drive == MotorDrive::kVoltage;
  in.stall_torque = motor.present ? motor.stall_torque : 1.0;
  in.no_load_speed = motor.present ? motor.no_load_speed : 1.0;
  in.coulomb = sc.actuator.friction.coulomb;
  in.smoothing = sc.actuator.friction.smoothing;
  in.encoder_counts = sc.sensors.present ? sc.sensors.encoder_counts : 0;
  return in;
}

LaneSharedInputs SharedOf(const PlantParams& nominal, const Scenario& sc, const LaneBatchOptions& options,
                          const std::vector<LaneRun>& runs) {
  LaneSharedInputs s;
  for (int p = 0; p < kNumPlantParams; ++p) s.nominal[p] = PlantParamAt(nominal, p);
  s.samples = SampleCount(sc.duration, sc.controller.Ts);
  s.Ts = sc.controller.Ts;
  s.substeps = sc.controller.substeps;
  s.duration = sc.duration;
  s.sensors = sc.sensors.present;
  for (const LaneRun& r : runs) s.delay = std::max(s.delay, r.scenario->sensors.delay);
  for (const LaneRun& r : runs) s.filter = s.filter || AnyLowpass(r.scenario->controller.lowpass);
  for (const LaneRun& r : runs) {
    const ActuatorModel& a = r.scenario->actuator;
    s.wheels = s.wheels || a.motor.present || a.friction.coulomb > 0;
    s.encoders = s.encoders || (r.scenario->sensors.present && r.scenario->sensors.encoder_counts > 0);
  }
  s.excited = sc.excitation.active();
  s.jittered = sc.clock.jitter > 0;
  s.disturbance_channel = sc.disturbance.channel == Channel::kU1 ? 0 : 1;
  s.metrics = options.bands != nullptr;
  if (options.bands) s.bands = *options.bands;
  s.row_stride = options.row_stride;
  s.external = options.external;
  return s;
}

bool SameReference(const Reference& a, const Reference& b) {
  return a.type == b.type && a.x0 == b.x0 && a.y0 == b.y0 && a.heading == b.heading && a.v == b.v &&
         a.radius == b.radius;
}
bool SameMultisine(const Multisine& a, const Multisine& b) {
  return a.amplitude == b.amplitude && a.f_min == b.f_min && a.f_max == b.f_max && a.components == b.components;
}

}  // namespace

int MachineLanes() { return MachineCode().width(); }
const char* LaneInstructionSet() { return MachineCode().name; }

int Lanes() { return lanes_setting > 0 ? lanes_setting : MachineLanes(); }
void SetLanes(int lanes) {
  if (lanes < 0 || lanes > MachineLanes()) {
    throw std::invalid_argument("--lanes " + std::to_string(lanes) + ": this machine runs 1 to " +
                                std::to_string(MachineLanes()) + " lanes (" + LaneInstructionSet() + ")");
  }
  lanes_setting = lanes;
}

bool ShareLanes(const Scenario& a, const Scenario& b) {
  const ControllerOptions &x = a.controller, &y = b.controller;
  return a.duration == b.duration && x.Ts == y.Ts && x.substeps == y.substeps &&
         SameReference(a.reference, b.reference) && a.disturbance.channel == b.disturbance.channel &&
         a.disturbance.amplitude == b.disturbance.amplitude && a.disturbance.frequency == b.disturbance.frequency &&
         a.disturbance.phase == b.disturbance.phase && SameMultisine(a.excitation.u1, b.excitation.u1) &&
         SameMultisine(a.excitation.u2, b.excitation.u2) && a.clock.jitter == b.clock.jitter &&
         a.clock.seed == b.clock.seed && a.sensors.present == b.sensors.present;
}

std::vector<LaneResult> RunBatch(const PlantParams& nominal, const std::vector<LaneRun>& runs,
                                 const LaneBatchOptions& options) {
  const LaneCode& code = MachineCode();
  if (runs.empty() || static_cast<int>(runs.size()) > code.width()) {
    throw std::logic_error("RunBatch: 1 to " + std::to_string(code.width()) + " runs");
  }
  const Scenario& sc = *runs.front().scenario;
  if (options.external && runs.size() != 1) throw std::logic_error("RunBatch: an external controller runs one run");
  std::vector<LaneRunInputs> inputs;
  for (const LaneRun& r : runs) {
    if (!ShareLanes(sc, *r.scenario)) throw std::logic_error("RunBatch: runs of different time lines");
    inputs.push_back(InputsOf(r));
  }
  ScenarioTimeline timeline(sc);
  std::vector<LaneResult> out(runs.size());
  code.run(SharedOf(nominal, sc, options, runs), inputs.data(), static_cast<int>(runs.size()), timeline,
           options.sink, out.data());
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> LaneBatches(const std::vector<LaneRun>& runs, int lanes) {
  const std::size_t width = static_cast<std::size_t>(std::max(1, std::min(lanes, Lanes())));
  std::vector<std::pair<std::size_t, std::size_t>> batches;
  std::size_t begin = 0;
  while (begin < runs.size()) {
    std::size_t end = begin + 1;
    while (end < runs.size() && end - begin < width && ShareLanes(*runs[begin].scenario, *runs[end].scenario)) ++end;
    batches.emplace_back(begin, end);
    begin = end;
  }
  return batches;
}

std::vector<RunMetrics> EvaluateInLanes(const PlantParams& nominal, const std::vector<LaneRun>& runs,
                                        const Bands& bands) {
  std::vector<RunMetrics> metrics(runs.size());
  LaneBatchOptions options;
  options.bands = &bands;
  for (const auto& [begin, end] : LaneBatches(runs)) {
    const std::vector<LaneRun> batch(runs.begin() + static_cast<std::ptrdiff_t>(begin),
                                     runs.begin() + static_cast<std::ptrdiff_t>(end));
    const std::vector<LaneResult> results = RunBatch(nominal, batch, options);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      metrics[begin + i] = FinishMetrics(results[i].sums, batch[i].scenario->duration, results[i].summary.outcome);
    }
  }
  return metrics;
}

}  // namespace twbmr
