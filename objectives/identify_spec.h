// What `twbmr identify` estimates (the job's `identify:` section, docs/model.md §9) and
// how `twbmr log` makes a synthetic log to try it on (the `log:` section).
#pragma once

#include <string>
#include <vector>

namespace twbmr {

// Logged channels that carry measurement noise, in the log's column order.
enum LogChannel : int { kLogX = 0, kLogY, kLogBeta, kLogAlpha, kLogV, kLogAlphaDot, kLogBetaDot, kNumLogChannels };
inline constexpr const char* kLogChannelNames[kNumLogChannels] = {"x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot"};

// Standard deviations of the sensor noise per channel (m, rad, m/s, rad/s).
struct NoiseLevels {
  double sigma[kNumLogChannels] = {0.005, 0.005, 0.002, 0.002, 0.005, 0.01, 0.01};
};

// One free plant parameter: its index in kPlantParamNames, start and bounds.
struct FreeParameter {
  int param = 0;
  double initial = 0;
  double lower = 0;
  double upper = 0;
};

enum class IdentifyMethod { kEquationError, kMultipleShooting };
enum class LossType { kNone, kHuber, kCauchy };

struct IdentifySpec {
  std::string log;  // resolved against the job file's directory
  IdentifyMethod method = IdentifyMethod::kEquationError;
  std::vector<FreeParameter> free;
  NoiseLevels noise;
  LossType loss = LossType::kNone;
  double loss_scale = 1.0;   // in units of the whitened residual (noise standard deviations)
  // Equation error: Savitzky-Golay window (odd, samples) and polynomial order.
  int window = 101;
  int order = 3;
  // Multiple shooting: segment length (s).
  double segment = 0.2;
  int max_iterations = 100;
};

// `twbmr log`: which scenario to run and the noise added to the logged
// states (the torques are logged exactly as applied).
struct LogSpec {
  std::string scenario;     // empty: the job's first
  unsigned long seed = 1;
  NoiseLevels noise;
  double outlier_fraction = 0;  // fraction of samples with one channel spiked
  double outlier_size = 20;     // spike size, in noise standard deviations
};

}  // namespace twbmr
