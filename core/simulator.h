// The sampled closed loop of docs/model.md §5: the controller runs at t_k = k Ts on the
// measured state, its torques are held while classic RK4 integrates the true
// plant with step Ts / substeps.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "base/interrupt.h"
#include "core/controller.h"
#include "core/plant_model.h"
#include "core/rk4.h"
#include "core/scenario.h"

namespace twbmr {

// How a run ended.
enum class Outcome : std::uint8_t {
  kCompleted,  // reached the scenario's duration
  kFell,       // |alpha| >= pi/2
  kNonFinite,  // a state or a control was not finite
  kSingular,   // |zeta g1 + gamma g2| < 1e-12
  kStopped,    // the sink asked to stop (e.g. a pruned evaluation)
};

const char* OutcomeName(Outcome o);

// The robot fell or the run broke down; a stopped run has not failed.
inline bool Failed(Outcome o) { return o == Outcome::kFell || o == Outcome::kNonFinite || o == Outcome::kSingular; }

// Row k of a run (docs/model.md §5, §8): the state at t_k, the controls computed there
// and the errors.
struct Sample {
  int k = 0;
  double t = 0;
  State s;
  State seen;  // what the sensors handed the controller (before its filter); set only where the scenario has sensors
  ControlOutput control;
  ReferenceSample ref;
};

struct RunSummary {
  Outcome outcome = Outcome::kCompleted;
  int rows = 0;       // rows emitted
  double t_end = 0;   // time of the last row
};

// The most work one run may ask for (docs/guarantees.md, "Limits and stops"). A job beyond them is
// refused when it is read, before it can exhaust memory (a recorded row is
// about 600 B) or keep a stop waiting.
inline constexpr double kMaxSamplesPerRun = 1e6;    // round(duration / Ts) + 1
inline constexpr double kMaxRk4StepsPerRun = 1e8;   // samples x substeps
// How often a run looks for SIGINT/SIGTERM, in samples.
inline constexpr int kInterruptCheckSamples = 256;

// Number of samples of a run of the given duration: round(T / Ts) + 1.
inline int SampleCount(double duration, double Ts) { return static_cast<int>(std::lround(duration / Ts)) + 1; }

// The torques a scenario's plant receives over a step: the commanded ones
// through the actuator's lag (from the sample time t_k), with the
// disturbance, evaluated at the stage times, on its channel.
struct DisturbedInputs {
  double u1, u2;
  const Disturbance& d;
  const Actuator& actuator;
  double t_k;
  std::pair<double, double> operator()(double tau) const {
    const double dist = d.At(tau);
    const double w1 = actuator.u1_at(u1, tau - t_k), w2 = actuator.u2_at(u2, tau - t_k);
    return {d.channel == Channel::kU1 ? w1 + dist : w1, d.channel == Channel::kU2 ? w2 + dist : w2};
  }
};

// Runs the scenario; sink(const Sample&) is called on every row and returns
// false to stop the run early. The controller runs on what the sensors hand
// it, through its measurement filter; the plant receives the commanded
// torques through the actuator's lag. No allocation per step (the sensors'
// delay line is allocated once per run), no virtual call. Throws RunInterrupted
// once SIGINT or SIGTERM has arrived.
template <class Sink>
RunSummary Simulate(const PlantParams& nominal, const Gains& gains, const Scenario& sc, Sink&& sink) {
  const ControllerOptions& opt = sc.controller;
  const Controller controller(nominal, gains, opt);
  ControllerState cstate;
  const int n = SampleCount(sc.duration, opt.Ts);
  const double h = opt.Ts / opt.substeps;
  RunSummary summary;
  Sample row;
  row.s = sc.initial;
  std::optional<Sensors> sensors;
  if (sc.sensors.present) sensors.emplace(sc.sensors);
  std::optional<MeasurementFilter> filter;
  if (AnyLowpass(opt.lowpass)) filter.emplace(opt.lowpass, opt.Ts);
  Actuator actuator(sc.actuator, opt.Ts);
  SampleClock clock(sc.clock);
  double offset = 0;  // t_k - k Ts
  for (int k = 0; k < n; ++k) {
    if (k % kInterruptCheckSamples == kInterruptCheckSamples - 1) ThrowIfInterrupted();
    row.k = k;
    row.t = k * opt.Ts + offset;
    row.ref = sc.reference.Evaluate(row.t);
    if (sensors || filter) {
      // What the controller is handed (late and noisy, or the truth), then filtered.
      const State& handed = sensors ? sensors->Measure(k, row.s) : row.s;
      if (sensors) row.seen = handed;
      row.control = controller.Step(filter ? filter->Filter(handed) : handed, row.ref, &cstate);
      // The row's errors are the robot's true ones; the controller's were of what it saw.
      const TrackingErrors e = ComputeTrackingErrors(row.s, row.ref);
      row.control.e_x = e.e_x;
      row.control.e_y = e.e_y;
      row.control.e_beta = e.e_beta;
    } else {
      row.control = controller.Step(row.s, row.ref, &cstate);
    }
    if (sc.excitation.active()) {
      ApplyTorques(row.control.u1 + sc.excitation.u1.At(row.t), row.control.u2 + sc.excitation.u2.At(row.t),
                   opt.torque_limit, &row.control);
    }
    summary.rows = k + 1;
    summary.t_end = row.t;
    Outcome failure = Outcome::kCompleted;
    if (!row.s.allFinite()) {
      failure = Outcome::kNonFinite;
    } else if (std::abs(row.s[kAlpha]) >= M_PI / 2) {
      failure = Outcome::kFell;
    } else if (row.control.singular) {
      failure = Outcome::kSingular;
    } else if (!std::isfinite(row.control.u1) || !std::isfinite(row.control.u2)) {
      failure = Outcome::kNonFinite;
    }
    const bool go_on = sink(static_cast<const Sample&>(row));
    if (failure != Outcome::kCompleted) {
      summary.outcome = failure;
      return summary;
    }
    if (!go_on) {
      summary.outcome = Outcome::kStopped;
      return summary;
    }
    if (k + 1 == n) break;
    const DisturbedInputs inputs{row.control.u1, row.control.u2, sc.disturbance, actuator, row.t};
    if (clock.jittered()) {
      offset = clock.NextOffset();
      const double period = (k + 1) * opt.Ts + offset - row.t;
      const double hj = period / opt.substeps;
      for (int j = 0; j < opt.substeps; ++j) row.s = Rk4Step(sc.plant, row.s, row.t + j * hj, hj, inputs);
      actuator.AdvanceOver(row.control.u1, row.control.u2, period);
      continue;
    }
    for (int j = 0; j < opt.substeps; ++j) row.s = Rk4Step(sc.plant, row.s, row.t + j * h, h, inputs);
    actuator.Advance(row.control.u1, row.control.u2);
  }
  return summary;
}

// All rows of a run, kept (for files and figures; the tuner keeps none).
std::vector<Sample> RecordRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc,
                              RunSummary* summary = nullptr);

}  // namespace twbmr
