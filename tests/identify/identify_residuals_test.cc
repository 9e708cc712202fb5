// The identification residuals' automatic derivatives against central finite
// differences (ceres::NumericDiffCostFunction on the same functor), at a point
// of the example log with parameters away from the truth, for every block.
#include "objectives/identify_residuals.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "io/job_reader.h"
#include "identify/synthetic_log.h"
#include "objectives/savitzky_golay.h"
#include "objectives/wheel_torques.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

// The paper's plant, perturbed (every parameter enters with a non-zero
// slope), with sensor biases and a lag of 4 ms.
constexpr double kLag = 0.004;
std::array<double, kNumRobotParams> Theta() {
  PlantParams p;
  p.m_p = 29;
  p.c = 0.8;
  p.J = 0.03;
  p.I_B = 0.02;
  std::array<double, kNumRobotParams> theta{};
  for (int i = 0; i < kNumPlantParams; ++i) theta[i] = PlantParamAt(p, i);
  theta[kBiasAlpha] = 0.01;
  theta[kBiasV] = -0.02;
  theta[kBiasAlphaDot] = 0.03;
  theta[kBiasBetaDot] = -0.01;
  theta[kActuatorTau] = kLag;
  return theta;
}

// Every robot parameter free, in order: the derivatives in all of them.
BlockLayout AllFree() {
  BlockLayout layout;
  layout.n = kNumRobotParams;
  for (int i = 0; i < kNumRobotParams; ++i) layout.index[i] = i;
  return layout;
}

LogData ExampleLog() {
  const Job job = LoadJob(kSource + "/configs/identify.yaml");
  return MakeSyntheticLog(job.plant, *job.gains, *job.FindScenario("excited"), *job.log);
}

// Jacobians of two cost functions of the same residual, block by block.
void ExpectSameJacobians(const ceres::CostFunction& autodiff, const ceres::CostFunction& numeric,
                         const std::vector<const double*>& blocks, double tolerance) {
  const int m = autodiff.num_residuals();
  const std::vector<int32_t>& sizes = autodiff.parameter_block_sizes();
  std::vector<std::vector<double>> ja(sizes.size()), jn(sizes.size());
  std::vector<double*> pa, pn;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    ja[b].resize(static_cast<std::size_t>(m * sizes[b]));
    jn[b].resize(ja[b].size());
    pa.push_back(ja[b].data());
    pn.push_back(jn[b].data());
  }
  std::vector<double> ra(m), rn(m);
  ASSERT_TRUE(autodiff.Evaluate(blocks.data(), ra.data(), pa.data()));
  ASSERT_TRUE(numeric.Evaluate(blocks.data(), rn.data(), pn.data()));
  // Tolerances relative to each residual row's largest derivative: the
  // continuity rows are scaled by 1 / (0.01 sigma).
  std::vector<double> row_scale(m, 1.0);
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    for (std::size_t i = 0; i < jn[b].size(); ++i) {
      row_scale[i / sizes[b]] = std::max(row_scale[i / sizes[b]], std::abs(jn[b][i]));
    }
  }
  int compared = 0;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    for (std::size_t i = 0; i < ja[b].size(); ++i) {
      EXPECT_NEAR(ja[b][i], jn[b][i], tolerance * row_scale[i / sizes[b]])
          << "block " << b << ", residual " << i / sizes[b] << ", parameter " << i % sizes[b];
      compared += ja[b][i] != 0;
    }
  }
  EXPECT_GT(compared, 0);
}

TEST(IdentifyResiduals, EquationErrorAutodiffMatchesFiniteDifferences) {
  const LogData log = ExampleLog();
  const SavitzkyGolay sg(101, 3);
  WheelTorques torques;
  torques.Update(log, kLag, &sg);
  EquationErrorResidual r;
  r.s = {0.05, 0.3, -0.4, 0.2, 1.5, -6.0, 0.8, 3000};
  r.noise = {0.15, 0.3, 0.3, 0.0005};
  r.torques = &torques;
  const BlockLayout layout = AllFree();
  r.layout = &layout;
  const ceres::AutoDiffCostFunction<EquationErrorResidual, 3, kNumRobotParams> autodiff(new EquationErrorResidual(r));
  const ceres::NumericDiffCostFunction<EquationErrorResidual, ceres::CENTRAL, 3, kNumRobotParams> numeric(
      new EquationErrorResidual(r));
  const std::array<double, kNumRobotParams> theta = Theta();
  ExpectSameJacobians(autodiff, numeric, {theta.data()}, 1e-6);
}

// A segment of samples 2000 .. 2050 from a start off the log's, its
// automatic derivatives against central differences.
void ExpectSegmentJacobians(const SegmentResidual& r, const LogData& log, const std::array<double, kNumRobotParams>& theta) {
  const ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, kShootSize, kShootSize, kNumRobotParams> autodiff(
      new SegmentResidual(r), r.num_residuals());
  const ceres::NumericDiffCostFunction<SegmentResidual, ceres::CENTRAL, ceres::DYNAMIC, kShootSize, kShootSize,
                                       kNumRobotParams>
      numeric(new SegmentResidual(r), ceres::TAKE_OWNERSHIP, r.num_residuals());
  const double z0[kShootSize] = {log.v[2000] + 0.01, log.alpha[2000], log.alpha_dot[2000], log.beta_dot[2000]};
  const double z1[kShootSize] = {log.v[2050], log.alpha[2050], log.alpha_dot[2050], log.beta_dot[2050]};
  ExpectSameJacobians(autodiff, numeric, {z0, z1, theta.data()}, 1e-5);
}

TEST(IdentifyResiduals, SegmentAutodiffMatchesFiniteDifferences) {
  const LogData log = ExampleLog();
  WheelTorques torques;
  torques.Update(log, kLag, nullptr);
  const BlockLayout layout = AllFree();
  // Smooth losses only: Huber's kink defeats finite differences near it.
  for (LossType loss : {LossType::kNone, LossType::kCauchy}) {
    const SegmentResidual r{&log, &torques, &layout, 2000, 50, {0.005, 0.002, 0.01, 0.01}, {5e-5, 2e-5, 1e-4, 1e-4}, {loss, 2.0}};
    ExpectSegmentJacobians(r, log, Theta());
  }
}

// The same through a voltage-driven motor and the gearbox's friction (both
// smooth away from the battery's clamp, which the torques here stay below):
// the derivatives in the stall torque, the no-load speed and the friction
// are the automatic ones too.
TEST(IdentifyResiduals, SegmentThroughTheWheelDrivesMatchesFiniteDifferences) {
  const LogData log = ExampleLog();
  WheelTorques torques;
  torques.Update(log, kLag, nullptr);
  const BlockLayout layout = AllFree();
  DriveShape drive;
  drive.motor = true;
  drive.drive = MotorDrive::kVoltage;
  drive.friction = true;
  drive.smoothing = 0.5;
  const SegmentResidual r{&log, &torques, &layout, 2000, 50, {0.005, 0.002, 0.01, 0.01}, {5e-5, 2e-5, 1e-4, 1e-4},
                          {LossType::kNone, 2.0}, &drive};
  std::array<double, kNumRobotParams> theta = Theta();
  theta[kMotorStall] = 500;  // above every torque asked: the duty never clamps
  theta[kMotorNoLoad] = 40;
  theta[kFrictionCoulomb] = 0.5;
  ExpectSegmentJacobians(r, log, theta);
  const double z0[kShootSize] = {log.v[2000] + 0.01, log.alpha[2000], log.alpha_dot[2000], log.beta_dot[2000]};
  const double z1[kShootSize] = {log.v[2050], log.alpha[2050], log.alpha_dot[2050], log.beta_dot[2050]};
  // And the drive changes the residuals: it is in the path.
  const SegmentResidual bare{&log, &torques, &layout, 2000, 50, {0.005, 0.002, 0.01, 0.01}, {5e-5, 2e-5, 1e-4, 1e-4},
                             {LossType::kNone, 2.0}};
  std::vector<double> with(r.num_residuals()), without(r.num_residuals());
  r(z0, z1, theta.data(), with.data());
  bare(z0, z1, theta.data(), without.data());
  EXPECT_NE(with, without);
}

// The cache's derivatives in the lag against central differences of the
// cache recomputed at tau +- dtau, and its w against the closed form of a
// step: a command held from w = 0 reaches u (1 - exp(-t / tau)).
TEST(WheelTorques, DerivativesInTheLagMatchFiniteDifferences) {
  const LogData log = ExampleLog();
  const SavitzkyGolay sg(101, 3);
  WheelTorques at, up, down;
  const double dtau = 1e-7;
  at.Update(log, kLag, &sg);
  up.Update(log, kLag + dtau, &sg);
  down.Update(log, kLag - dtau, &sg);
  int compared = 0;
  for (int k = 200; k < log.size() - 200; k += 97) {
    const double dw = (up.w1[k] - down.w1[k]) / (2 * dtau);
    const double df = (up.filtered1[k] - down.filtered1[k]) / (2 * dtau);
    EXPECT_NEAR(at.dw1[k], dw, 1e-5 * (1 + std::abs(dw))) << k;
    EXPECT_NEAR(at.dfiltered1[k], df, 1e-5 * (1 + std::abs(df))) << k;
    compared += at.dw1[k] != 0;
  }
  EXPECT_GT(compared, 50);
}

TEST(WheelTorques, AHeldCommandApproachesItAsTheClosedFormSays) {
  LogData log;
  for (int k = 0; k < 200; ++k) {
    log.t.push_back(0.001 * k + (k % 3 == 1 ? 0.0002 : 0.0));  // a clock that jitters
    log.T_L.push_back(k == 0 ? 0.0 : 5.0);
    log.T_R.push_back(k == 0 ? 0.0 : 5.0);
  }
  FindSegments(&log, 5);
  WheelTorques torques;
  torques.Update(log, kLag, nullptr);
  for (int k = 1; k < 200; k += 13) {
    EXPECT_NEAR(torques.w1[k], 10.0 * (1 - std::exp(-(log.t[k] - log.t[1]) / kLag)), 1e-12) << k;
  }
}

}  // namespace
}  // namespace twbmr
