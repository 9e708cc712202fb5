// A built identification problem (identify/): the ceres problem with its
// parameter block, the wheel torques' cache at the block's lag, and what the
// statistics of the fit need afterwards. Internal to identify/.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "objectives/identify_residuals.h"
#include "objectives/savitzky_golay.h"
#include "objectives/wheel_torques.h"

namespace twbmr {

// Keeps the wheel torques' cache at the lag the solver evaluates next: ceres
// has written the point into the parameter block when it calls this.
class LagUpdate : public ceres::EvaluationCallback {
 public:
  LagUpdate(const LogData* log, const double* tau, const SavitzkyGolay* sg, WheelTorques* torques)
      : log_(log), tau_(tau), sg_(sg), torques_(torques) {}
  void PrepareForEvaluation(bool /*jacobians*/, bool new_point) override {
    if (new_point && *tau_ != torques_->tau) torques_->Update(*log_, *tau_, sg_);
  }

 private:
  const LogData* log_;
  const double* tau_;
  const SavitzkyGolay* sg_;
  WheelTorques* torques_;
};

// Everything a built problem needs to stay alive.
struct IdentifyProblem {
  ceres::Problem::Options options;
  std::unique_ptr<ceres::Problem> problem;
  std::unique_ptr<ceres::LossFunction> loss;
  std::unique_ptr<SavitzkyGolay> sg;  // equation error only
  WheelTorques torques;
  DriveShape drive;  // the motor and the gearbox the residuals drive the wheels through
  std::unique_ptr<LagUpdate> lag_update;
  double theta[kNumRobotParams];  // every robot parameter, the free ones as last solved
  BlockLayout layout;
  int block_size = kSmallBlock;
  double block[kNumRobotParams] = {};  // the solver's: the free parameters, then padding
  std::vector<std::array<double, kShootSize>> segment_states;  // multiple shooting only
  std::vector<double*> blocks;  // theta first
  std::vector<ceres::ResidualBlockId> residual_blocks;
  std::vector<std::string> channels;
  std::vector<double> channel_sigma;  // to turn whitened residuals back into units
  int correlation_lags = 20;
};

}  // namespace twbmr
