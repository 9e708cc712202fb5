// What `twbmr identify` estimates (the job's `identify:` section, docs/model.md §9) and
// how `twbmr log` makes a synthetic log to try it on (the `log:` section).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/actuator.h"
#include "core/robot_parameters.h"

namespace twbmr {

// Logged channels that carry measurement noise, in the log's column order.
enum LogChannel : int { kLogX = 0, kLogY, kLogBeta, kLogAlpha, kLogV, kLogAlphaDot, kLogBetaDot, kNumLogChannels };
inline constexpr const char* kLogChannelNames[kNumLogChannels] = {"x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot"};

// Standard deviations of the sensor noise per channel (m, rad, m/s, rad/s).
struct NoiseLevels {
  double sigma[kNumLogChannels] = {0.005, 0.005, 0.002, 0.002, 0.005, 0.01, 0.01};
};

// The sensors' latency, which is a whole number of samples, is not a
// parameter of the fit: it is profiled, one fit per candidate, and reported
// under this name.
inline constexpr const char* kDelayName = "sensors.delay";

// One free parameter: its robot parameter index (core/robot_parameters.h), start and bounds.
struct FreeParameter {
  int param = 0;
  double initial = 0;
  double lower = 0;
  double upper = 0;
};

// A plant parameter held fixed at the plant's value whose own uncertainty
// (a CAD value, say) the estimates' covariance carries (identify.consider).
struct ConsideredParameter {
  int param = 0;
  double std_dev = 0;  // absolute, in the parameter's unit
};

enum class IdentifyMethod { kEquationError, kMultipleShooting };

// The signals a log carries, in SI units once read.
enum LogSignal : int { kLogT = 0, kLogSigX, kLogSigY, kLogSigBeta, kLogSigAlpha, kLogSigV, kLogSigAlphaDot, kLogSigBetaDot, kLogTL, kLogTR, kNumLogSignals };
inline constexpr const char* kLogSignalNames[kNumLogSignals] = {"t", "x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot", "T_L", "T_R"};
inline constexpr bool kLogSignalRequired[kNumLogSignals] = {true, false, false, false, true, true, true, true, true, true};

// Where a signal stands in a log and how its numbers become SI units:
// value = scale * number + offset.
struct LogColumn {
  std::string column;
  double scale = 1, offset = 0;
  std::string where;  // "job.yaml:12:7: identify.columns.alpha", for messages; empty: the default layout
};

// A log's layout: the column of each signal (empty: not read), and the
// longest sample period read as jitter rather than as a gap.
struct LogLayout {
  std::array<LogColumn, kNumLogSignals> columns;
  double max_gap = 5;  // in median sample periods: a longer period splits the log into segments
  std::string where;   // of the `columns:` mapping; empty: the default layout

  // twbmr's own layout: every signal under its own name, in SI units.
  static LogLayout Default() {
    LogLayout l;
    for (int i = 0; i < kNumLogSignals; ++i) l.columns[i].column = kLogSignalNames[i];
    return l;
  }
};
enum class LossType { kNone, kHuber, kCauchy };

struct IdentifySpec {
  std::string log;  // resolved against the job file's directory
  LogLayout layout = LogLayout::Default();
  IdentifyMethod method = IdentifyMethod::kEquationError;
  std::vector<FreeParameter> free;
  std::vector<ConsideredParameter> consider;  // in the plant's parameter order
  NoiseLevels noise;
  LossType loss = LossType::kNone;
  double loss_scale = 1.0;   // in units of the whitened residual (noise standard deviations)
  // Equation error: Savitzky-Golay window (odd, samples) and polynomial order.
  int window = 101;
  int order = 3;
  // Multiple shooting: segment length (s).
  double segment = 0.2;
  int max_iterations = 100;
  // The latency profile: candidate delays 0 .. latency_max samples (0: the
  // readings are taken as on time, and no profile is run).
  int latency_max = 0;
  std::string latency_where;  // for messages
  // Values of the parameters not free: the sensor biases and the actuator's
  // time constant the job states (the plant's come with the plant).
  double bias[kNumBiases] = {0, 0, 0, 0};
  double time_constant = 0;
  // The job's motor and gearbox (docs/model.md §13): their drive and
  // smoothing, and the values of their parameters not free.
  MotorModel motor;
  FrictionModel friction;

  // The longest lag the fit may meet: the free lag's upper bound, else the
  // lag the job states (s).
  double LongestLag() const {
    for (const FreeParameter& f : free) {
      if (f.param == kActuatorTau) return f.upper;
    }
    return time_constant;
  }
};

// `twbmr log`: which scenario to run and the noise added to the logged
// states (the torques are logged exactly as applied).
struct LogSpec {
  std::string scenario;     // empty: the job's first
  unsigned long seed = 1;
  NoiseLevels noise;
  double outlier_fraction = 0;  // fraction of samples with one channel spiked
  double outlier_size = 20;     // spike size, in noise standard deviations
  bool noise_given = false;     // `noise:` was written (not allowed with a scenario's sensors)
  // A robot's clock: each sample time off its grid k Ts by up to this (s),
  // uniformly; 0: the grid.
  double jitter = 0;
  LogLayout layout = LogLayout::Default();  // the columns and units to write
};

}  // namespace twbmr
