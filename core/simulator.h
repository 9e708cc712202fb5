// The sampled closed loop of docs/model.md §5, one run at a time: the
// controller runs at t_k = k Ts on the measured state, its torques are held
// while classic RK4 integrates the true plant with step Ts / substeps.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "base/interrupt.h"
#include "core/controller.h"
#include "core/lanes.h"
#include "core/run_outcome.h"
#include "core/scenario.h"

namespace twbmr {

// Row k of a run (docs/model.md §5, §8): the state at t_k, the controls computed there
// and the errors.
struct Sample {
  int k = 0;
  double t = 0;
  State s;
  State seen;  // what the sensors handed the controller (before its filter); set only where the scenario has sensors
  ControlOutput control;
  ReferenceSample ref;
  double wheel_L = 0, wheel_R = 0;  // the torques the wheels get at t_k (docs/model.md §12, §13)
  bool voltage_limited = false;     // a motor could not give its wheel the torque asked
};


// The most work one run may ask for (docs/guarantees.md, "Limits and stops"). A job beyond them is
// refused when it is read, before it can exhaust memory (a recorded row is
// about 600 B) or keep a stop waiting.
inline constexpr double kMaxSamplesPerRun = 1e6;    // round(duration / Ts) + 1
inline constexpr double kMaxRk4StepsPerRun = 1e8;   // samples x substeps

// Number of samples of a run of the given duration: round(T / Ts) + 1.
inline int SampleCount(double duration, double Ts) { return static_cast<int>(std::lround(duration / Ts)) + 1; }

// Row i of a batch's rows as a Sample.
Sample SampleOf(const LaneRows& rows, int i, bool with_sensors);

// Runs the scenario; sink(const Sample&) is called on every row and returns
// false to stop the run early. The controller runs on what the sensors hand
// it, through its measurement filter; the plant receives the commanded
// torques through the actuator's lag. This is the batched loop of
// core/lanes.h with one run. Throws RunInterrupted once SIGINT or SIGTERM
// has arrived.
template <class Sink>
RunSummary Simulate(const PlantParams& nominal, const Gains& gains, const Scenario& sc, Sink&& sink) {
  class RowSink final : public LaneSink {
   public:
    RowSink(Sink& sink, bool with_sensors) : sink_(sink), with_sensors_(with_sensors) {}
    unsigned OnRow(const LaneRows& rows, const LaneProgress&) override {
      return sink_(static_cast<const Sample&>(SampleOf(rows, 0, with_sensors_))) ? 0u : 1u;
    }

   private:
    Sink& sink_;
    bool with_sensors_;
  } row_sink(sink, sc.sensors.present);
  LaneBatchOptions options;
  options.row_stride = 1;
  options.sink = &row_sink;
  return RunBatch(nominal, {LaneRun{&sc, &gains}}, options).front().summary;
}

// All rows of a run, kept (for files and figures; the tuner keeps none).
std::vector<Sample> RecordRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc,
                              RunSummary* summary = nullptr);

}  // namespace twbmr
