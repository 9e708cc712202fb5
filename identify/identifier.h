// Identification of plant parameters from a log with ceres: equation
// error or multiple shooting, then the covariance of the estimates and a check
// that the free set is identifiable at all.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/plant_params.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

struct ParameterEstimate {
  int param = 0;  // index in kPlantParamNames
  double initial = 0, value = 0, std_dev = 0;  // std_dev: standard deviation
  bool at_bound = false;

  // "0.25 %", or "> 100 %" once the std exceeds the value (a 0 estimate included).
  std::string RelativeStd() const;
};

struct IdentifyResult {
  IdentifyMethod method = IdentifyMethod::kEquationError;
  std::vector<ParameterEstimate> estimates;
  Eigen::MatrixXd correlation;    // of the estimates, in their order
  PlantParams plant;              // the nominal plant with the estimates in
  std::vector<std::string> channels;  // residual channels
  std::vector<double> rms;        // RMS residual per channel, in the channel's units
  int residuals = 0;
  int iterations = 0;
  std::string termination;
  double initial_cost = 0, final_cost = 0;  // ceres' 1/2 sum of squared whitened residuals
  double condition = 0;           // of the Jacobian in relative units, free parameters only
  std::string covariance;         // sparse_qr or dense_svd
  double std_scale = 1;           // factor applied to ceres' standard deviations (docs/identification.md)
  bool interrupted = false;
  double seconds = 0;
  std::vector<std::string> warnings;
};

// The free set cannot be determined: `what()` names the combination.
class NotIdentifiable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// progress: a line on stderr with the solver's iterations and cost.
IdentifyResult Identify(const PlantParams& nominal, const IdentifySpec& spec, const LogData& log, bool progress = false);

// Open-loop re-simulation of the log in segments of `segment` seconds, each
// started from the (smoothed) logged state, with the logged torques held: what a fit
// figure compares with the log. Columns v, alpha, alpha_dot, beta_dot.
std::vector<Eigen::Vector4d> ResimulateInSegments(const PlantParams& plant, const LogData& log, double segment);

}  // namespace twbmr
