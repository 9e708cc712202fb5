// What the lanes' code (core/lane_kernel.cc, compiled once per instruction
// set) is handed and hands back: plain values only, so that the code built
// for one instruction set shares no inline function of the rest of the
// toolkit. core/lanes.cc fills these from scenarios.
#pragma once

#include <cstdint>

#include "core/gains.h"
#include "core/plant_params.h"
#include "core/reference.h"
#include "core/run_metrics.h"
#include "core/state.h"

namespace twbmr {

// The widest vector of doubles any instruction set here has (AVX-512).
inline constexpr int kMaxLanes = 8;

// How often a run looks for SIGINT/SIGTERM, in samples.
inline constexpr int kInterruptCheckSamples = 256;

// What differs between the runs of one batch.
struct LaneRunInputs {
  double plant[kNumPlantParams];  // the true plant, in kPlantParamNames order
  double initial[kStateSize];
  double gains[kNumGains];        // in kGainNames order
  double r1, r2;                  // q1/p1 and q2/p2
  double c2, c4;                  // the terminal gains, 0 for HSMC
  double eps, boundary_layer;
  bool has_limit;
  double torque_limit;
  double lowpass_a[kStateSize];   // the filter's coefficients; 1: the channel passes
  double noise[kStateSize], bias[kStateSize];
  std::uint64_t seed;             // the sensors' noise stream
  int delay;                      // the sensors' delay, samples
  double time_constant;           // the actuator's lag; at most kIdealLag: ideal
  bool motor;                     // a motor on a battery (docs/model.md §13)
  bool voltage_drive;             // its drive: true a plain duty, false a current loop
  double stall_torque, no_load_speed;
  double coulomb, smoothing;      // the gearbox's friction; coulomb 0: none
  double encoder_counts;          // counts per revolution; 0: no encoders
};

// A controller outside twbmr run in the loop in place of the lanes' own (an
// exported controller, compiled): each sample it is handed what the lanes'
// controller is handed before its filter, and the reference, and gives the
// wheel torques T_L, T_R the plant then receives. One run per batch.
class ExternalController {
 public:
  virtual void Step(const double reading[kStateSize], const ReferenceSample& ref, double torque[2]) = 0;

 protected:
  ~ExternalController() = default;
};

// What the runs of one batch share.
struct LaneSharedInputs {
  double nominal[kNumPlantParams];  // the controller's model
  int samples = 0;                  // rows of a completed run
  double Ts = 0;
  int substeps = 1;
  double duration = 0;
  bool sensors = false;             // false: the controller is handed the true state
  int delay = 0;                    // the longest of the lanes' sensor delays, samples
  bool filter = false;              // any lane filters
  bool excited = false;             // known torques are added (identification runs)
  bool jittered = false;            // the sample clock jitters
  bool wheels = false;              // any lane has a motor or gearbox friction
  bool encoders = false;            // any lane reads wheel encoders
  int disturbance_channel = 0;      // 0: on u1, 1: on u2
  bool metrics = false;             // accumulate RunMetrics sums
  ExternalController* external = nullptr;  // in place of the lanes' controller (one run)
  Bands bands;
  int row_stride = 0;               // rows handed to the sink every row_stride samples; 0: none
};

// The inputs that depend only on time, evaluated outside the lanes' code.
class LaneTimeline {
 public:
  virtual ReferenceSample Reference(double t) const = 0;
  virtual double Disturbance(double tau) const = 0;
  virtual double ExcitationU1(double t) const = 0;
  virtual double ExcitationU2(double t) const = 0;
  virtual double NextOffset() = 0;
  virtual void CheckInterrupt() const = 0;

 protected:
  ~LaneTimeline() = default;
};

// Row k of every lane, by field and lane.
struct LaneRows {
  int k = 0;
  double t = 0;
  unsigned active = 0;  // bit i: lane i has this row
  ReferenceSample ref;
  double s[kStateSize][kMaxLanes], seen[kStateSize][kMaxLanes];
  double u1[kMaxLanes], u2[kMaxLanes], T_L[kMaxLanes], T_R[kMaxLanes];
  double wheel_L[kMaxLanes], wheel_R[kMaxLanes];  // the torques the wheels get at the sample
  double voltage_limited[kMaxLanes];              // 1: a motor could not give the torque asked
  double e_x[kMaxLanes], e_y[kMaxLanes], e_beta[kMaxLanes];
  double V_r[kMaxLanes], beta_dot_r[kMaxLanes], S[kMaxLanes], S_beta[kMaxLanes];
  double singular[kMaxLanes];  // 1: |zeta g1 + gamma g2| < 1e-12
};

// The metric sums so far of a lane, for a sink that prunes.
class LaneProgress {
 public:
  virtual MetricSums Sums(int lane) const = 0;

 protected:
  ~LaneProgress() = default;
};

class LaneSink {
 public:
  // Called on rows k = 0, row_stride, 2 row_stride, ...; returns the lanes
  // (as bits) that stop here.
  virtual unsigned OnRow(const LaneRows& rows, const LaneProgress& progress) = 0;

 protected:
  ~LaneSink() = default;
};

struct LaneResult {
  RunSummary summary;
  MetricSums sums{};
};

}  // namespace twbmr
