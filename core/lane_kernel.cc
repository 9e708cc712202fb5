// The closed loop of docs/model.md §5 for several runs at once, one per lane
// of the widest vector of doubles this file is compiled for. It is compiled
// once per instruction set (core/CMakeLists.txt), each into its own
// namespace TWBMR_LANE_NS; core/lanes.cc picks the one the processor runs.
//
// Every lane executes the same instructions whatever the other lanes hold,
// so a run's result does not depend on how many runs share its vector: one
// run alone is this code with one active lane.
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "core/actuator.h"
#include "core/lane_inputs.h"
#include "core/lowpass.h"
#include "core/plant_model.h"
#include "core/rk4.h"
#include "core/run_metrics.h"

namespace twbmr {
namespace TWBMR_LANE_NS {
namespace {

// clang-format off
#include "core/lane_vector-inl.h"
#include "core/lane_controller-inl.h"
#include "core/lane_devices-inl.h"
// clang-format on

class Progress final : public LaneProgress {
 public:
  explicit Progress(const MetricsObserverT<L, M>* observer) : observer_(observer) {}
  MetricSums Sums(int lane) const override {
    const MetricSumsT<L>& s = observer_->sums();
    MetricSums out;
    ForEachSum(out, s, [lane](double& one, const L& all) { one = LaneOf(all, lane); });
    return out;
  }

 private:
  const MetricsObserverT<L, M>* observer_;
};

void FillRows(int k, double t, unsigned active, const ReferenceSample& ref, const LaneState& s, const LaneState* seen,
              const Control& c, LaneRows* rows) {
  rows->k = k;
  rows->t = t;
  rows->active = active;
  rows->ref = ref;
  for (int i = 0; i < kStateSize; ++i) {
    StoreTo(s[i], rows->s[i]);
    if (seen) StoreTo((*seen)[i], rows->seen[i]);
  }
  StoreTo(c.u1, rows->u1);
  StoreTo(c.u2, rows->u2);
  StoreTo(c.T_L, rows->T_L);
  StoreTo(c.T_R, rows->T_R);
  StoreTo(c.e.e_x, rows->e_x);
  StoreTo(c.e.e_y, rows->e_y);
  StoreTo(c.e.e_beta, rows->e_beta);
  StoreTo(c.V_r, rows->V_r);
  StoreTo(c.beta_dot_r, rows->beta_dot_r);
  StoreTo(c.S, rows->S);
  StoreTo(c.S_beta, rows->S_beta);
  StoreTo(IfElse(c.singular, L(1.0), L(0.0)), rows->singular);
}

// How a lane that stops at this row ended, failures first.
Outcome FailureOf(unsigned bit, unsigned non_finite_state, unsigned fell, unsigned singular, unsigned non_finite_u) {
  if (non_finite_state & bit) return Outcome::kNonFinite;
  if (fell & bit) return Outcome::kFell;
  if (singular & bit) return Outcome::kSingular;
  if (non_finite_u & bit) return Outcome::kNonFinite;
  return Outcome::kCompleted;
}

// The external controller's torques for lane 0 in place of the lanes' own;
// the sums follow from them (u1 = T_L + T_R, u2 = T_R - T_L).
void ExternalTorques(ExternalController* external, const LaneState& handed, const ReferenceSample& ref, Control* c) {
  double reading[kStateSize], torque[2];
  for (int i = 0; i < kStateSize; ++i) reading[i] = LaneOf(handed[i], 0);
  external->Step(reading, ref, torque);
  c->T_L = L(torque[0]);
  c->T_R = L(torque[1]);
  c->u1 = c->T_L + c->T_R;
  c->u2 = c->T_R - c->T_L;
}

}  // namespace

int LaneWidth() { return Width(); }

void RunLanes(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n, LaneTimeline& timeline,
              LaneSink* sink, LaneResult* out) {
  PlantParamsT<L> plant;
  for (int p = 0; p < kNumPlantParams; ++p) PlantParamAt(plant, p) = Gather(n, [&](int i) { return lanes[i].plant[p]; });
  LaneState s;
  for (int c = 0; c < kStateSize; ++c) s[c] = Gather(n, [&](int i) { return lanes[i].initial[c]; });
  LaneController controller(shared, lanes, n);
  std::vector<LaneSensors> sensors;
  if (shared.sensors) sensors.emplace_back(shared, lanes, n);
  std::vector<LaneFilter> filter;
  if (shared.filter) filter.emplace_back(lanes, n);
  LaneActuator actuator(shared, lanes, n);
  const LaneWheels wheels(lanes, n, plant);
  std::vector<LaneEncoders> encoders;
  if (shared.encoders) encoders.emplace_back(lanes, n, plant, shared.Ts);
  LaneEncoders* encoder = encoders.empty() ? nullptr : &encoders.front();
  MetricsObserverT<L, M> observer(shared.duration, shared.Ts, shared.bands, controller.limit(), controller.has_limit());
  const Progress progress(&observer);
  LaneRows rows;

  const unsigned all = n >= 32 ? ~0u : (1u << n) - 1;
  unsigned active = all;
  M active_mask = MaskOf(active);
  for (int i = 0; i < n; ++i) out[i] = LaneResult{};
  const double Ts = shared.Ts;
  const double h = Ts / shared.substeps;
  double offset = 0;  // t_k - k Ts
  for (int k = 0; k < shared.samples; ++k) {
    if (k % kInterruptCheckSamples == kInterruptCheckSamples - 1) timeline.CheckInterrupt();
    const double t = k * Ts + offset;
    const ReferenceSample ref = timeline.Reference(t);
    Control c;
    // What the controller is handed: late and noisy, or the truth.
    if (encoder) encoder->Read(k);
    const LaneState& handed = sensors.empty() ? s : sensors.front().Measure(k, s, encoder);
    const LaneState* seen = sensors.empty() ? nullptr : &handed;
    if (!sensors.empty() || !filter.empty()) {
      c = controller.Step(filter.empty() ? handed : filter.front().Filter(handed), ref);
      // The row's errors are the robot's true ones; the controller's were of what it saw.
      c.e = TrackingErrors(s, ref);
    } else {
      c = controller.Step(s, ref);
    }
    if (shared.external) ExternalTorques(shared.external, handed, ref, &c);
    if (shared.excited) {
      ApplyTorques(c.u1 + L(timeline.ExcitationU1(t)), c.u2 + L(timeline.ExcitationU2(t)), controller.has_limit(),
                   controller.limit(), &c);
    }
    M finite_state = FiniteOf(s[0]);
    for (int i = 1; i < kStateSize; ++i) finite_state = BothOf(finite_state, FiniteOf(s[i]));
    const M fell_mask = AbsOf(s[kAlpha]) >= L(M_PI / 2);
    const M finite_u = BothOf(FiniteOf(c.u1), FiniteOf(c.u2));
    // The lanes' masks are read one by one only when some lane fails here.
    const bool any_failure = BitsOf(EitherOf(EitherOf(NotOf(finite_state), fell_mask),
                                             EitherOf(c.singular, NotOf(finite_u)))) & active;
    const unsigned non_finite_state = any_failure ? BitsOf(NotOf(finite_state)) & active : 0u;
    const unsigned fell = any_failure ? BitsOf(fell_mask) & active : 0u;
    const unsigned singular = any_failure ? BitsOf(c.singular) & active : 0u;
    const unsigned non_finite_u = any_failure ? BitsOf(NotOf(finite_u)) & active : 0u;
    // What the wheels get at the sample, and whether their motors can give it.
    std::pair<L, L> at_wheels = LaneWheels::Asked(c.u1, c.u2);
    M voltage_limited = MaskOf(0u);
    if (shared.wheels || actuator.lags()) {
      const auto [w1, w2] = actuator.At(c.u1, c.u2, 0.0);
      at_wheels = shared.wheels ? wheels.PerWheel(w1, w2, s) : LaneWheels::Asked(w1, w2);
      if (shared.wheels) voltage_limited = wheels.AtVoltageLimit(w1, w2, s);
      if (shared.metrics && shared.wheels) observer.CountVoltageLimit(BothOf(active_mask, voltage_limited));
    }
    if (shared.metrics) {
      const L z[kNumSignals] = {c.e.e_x, c.e.e_y, c.e.e_beta, s[kAlpha], s[kV] - L(ref.V_d)};
      observer.Observe(t, z, s[kAlpha], c.u1, c.u2, c.T_L, c.T_R, active_mask);
    }
    unsigned stop = 0;
    if (sink && shared.row_stride > 0 && k % shared.row_stride == 0) {
      FillRows(k, t, active, ref, s, seen, c, &rows);
      StoreTo(at_wheels.first, rows.wheel_L);
      StoreTo(at_wheels.second, rows.wheel_R);
      StoreTo(IfElse(voltage_limited, L(1.0), L(0.0)), rows.voltage_limited);
      stop = sink->OnRow(rows, progress) & active;
    }
    const unsigned failed = non_finite_state | fell | singular | non_finite_u;
    const unsigned ending = failed | stop | (k + 1 == shared.samples ? active : 0u);
    for (int i = 0; i < n; ++i) {
      const unsigned bit = 1u << i;
      if (!(ending & bit)) continue;
      out[i].summary.rows = k + 1;
      out[i].summary.t_end = t;
      out[i].summary.outcome = (failed & bit)  ? FailureOf(bit, non_finite_state, fell, singular, non_finite_u)
                               : (stop & bit) ? Outcome::kStopped
                                              : Outcome::kCompleted;
    }
    if (ending) {
      active &= ~ending;
      active_mask = MaskOf(active);
    }
    if (!active) break;

    const double t_k = t;
    const int channel = shared.disturbance_channel;
    const auto inputs = [&](const LaneState& x, double tau) {
      const L dist(timeline.Disturbance(tau));
      auto [w1, w2] = actuator.At(c.u1, c.u2, tau - t_k);
      if (shared.wheels) std::tie(w1, w2) = wheels.Received(w1, w2, x);
      return std::pair<L, L>{channel == 0 ? w1 + dist : w1, channel == 1 ? w2 + dist : w2};
    };
    const auto step = [&](double t0, double hs) {
      if (!encoder) return Rk4Step(plant, s, t0, hs, inputs);
      const LaneState next = Rk4Step(plant, s, t0, hs, inputs, [&](const LaneState& x, int m) { encoder->Stage(x, m); });
      encoder->Step(hs);
      return next;
    };
    if (shared.jittered) {
      offset = timeline.NextOffset();
      const double period = (k + 1) * Ts + offset - t;
      const double hj = period / shared.substeps;
      for (int j = 0; j < shared.substeps; ++j) s = step(t + j * hj, hj);
      actuator.AdvanceOver(c.u1, c.u2, period);
      continue;
    }
    for (int j = 0; j < shared.substeps; ++j) s = step(t + j * h, h);
    actuator.Advance(c.u1, c.u2);
  }
  if (shared.metrics) {
    for (int i = 0; i < n; ++i) out[i].sums = progress.Sums(i);
  }
}

}  // namespace TWBMR_LANE_NS
}  // namespace twbmr
