// Identification of a robot from its log with ceres: the plant's parameters,
// the sensors' biases and the actuator's lag by equation error or multiple
// shooting, the sensors' latency by a profile over whole samples, then the
// covariance of the estimates and a check that the free set is identifiable.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/plant_params.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

// The index ParameterEstimate uses for the latency (kDelayName), after the
// robot parameters'.
inline constexpr int kDelayParam = kNumRobotParams;
std::string EstimateName(int param);

struct ParameterEstimate {
  int param = 0;  // robot parameter index (core/robot_parameters.h), or kDelayParam
  double initial = 0, value = 0, std_dev = 0;  // std_dev: standard deviation
  bool at_bound = false;
  // A continuous parameter at a bound: which, and in place of a std the
  // one-sided 95 % limit on the other side (the value lies between the
  // bound and it), with the other estimates held at theirs.
  bool at_lower = false;
  double limit_95 = NAN;
  // The std's two parts (docs/identification.md): the log's noise alone, and
  // the considered parameters' uncertainty alone; std_dev^2 is their sum.
  double std_noise = NAN, std_consider = 0;

  // "0.25 %", or "> 100 %" once the std exceeds the value (a 0 estimate included).
  std::string RelativeStd() const;
};

// One candidate latency's fit.
struct LatencyCandidate {
  int delay = 0;     // samples
  double cost = 0;   // ceres' final cost
  double time_constant = 0;  // the lag it found (the job's where not free)
};

struct IdentifyResult {
  IdentifyMethod method = IdentifyMethod::kEquationError;
  std::vector<ParameterEstimate> estimates;  // the free parameters, then the latency where profiled
  Eigen::MatrixXd correlation;    // of the estimates, in their order
  PlantParams plant;              // the nominal plant with the estimates in
  double bias[kNumBiases] = {0, 0, 0, 0};  // the sensors' biases (the job's where not free)
  double time_constant = 0;       // the actuator's lag (the job's where not free)
  MotorModel motor;               // the motor and the gearbox (the job's where not free)
  FrictionModel friction;
  int delay = 0;                  // the latency, samples
  bool delay_profiled = false;
  std::vector<LatencyCandidate> profile;  // every candidate, by delay
  std::vector<std::string> channels;  // residual channels
  std::vector<double> rms;        // RMS residual per channel, in the channel's units
  std::vector<double> rms_whitened;  // the same in units of the stated noise
  int residuals = 0;
  int iterations = 0;
  std::string termination;
  double initial_cost = 0, final_cost = 0;  // ceres' 1/2 sum of squared whitened residuals
  double condition = 0;           // of the Jacobian in relative units, free parameters only
  std::string covariance;         // sparse_qr or dense_svd
  double std_scale = 1;           // factor applied to ceres' standard deviations (docs/identification.md)
  // The covariance of the free estimates (their order) in two parts: what
  // the log's noise leaves, and what the considered parameters' own
  // uncertainty adds, S P S' (docs/identification.md, "Consider
  // parameters"); std_dev and correlation are of their sum.
  Eigen::MatrixXd noise_covariance, consider_covariance;
  std::vector<ConsideredParameter> considered;  // identify.consider
  Eigen::MatrixXd sensitivity;  // d estimate_i / d considered_j, free estimates by considered parameters
  bool interrupted = false;
  double seconds = 0;
  std::vector<std::string> warnings;
};

// The free set cannot be determined: `what()` names the combination.
class NotIdentifiable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// progress: a line on stderr with the solver's iterations and cost, and one
// per latency candidate.
IdentifyResult Identify(const PlantParams& nominal, const IdentifySpec& spec, const LogData& log, bool progress = false);

// The log as the fit sees it at latency `delay`: row j's time and torques
// with the readings of row j + delay, for the rows of each segment that have
// readings up to `max_delay` later (so that every candidate fits the same
// rows).
LogData AlignReadings(const LogData& log, int delay, int max_delay);

// Open-loop re-simulation of an aligned log in stretches of `segment`
// seconds, each started from the (smoothed) logged state less the biases,
// with the logged torques through the identified lag: what a fit figure
// compares with the log. Columns v, alpha, alpha_dot, beta_dot, as the
// sensors read them (biases included).
std::vector<Eigen::Vector4d> ResimulateInSegments(const IdentifyResult& r, const LogData& log, double segment);

}  // namespace twbmr
