// The identification residuals' automatic derivatives against central finite
// differences (ceres::NumericDiffCostFunction on the same functor), at a point
// of the example log with parameters away from the truth, for every block.
#include "objectives/identify_residuals.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "io/job_reader.h"
#include "identify/synthetic_log.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

// The paper's plant, perturbed (every parameter enters with a non-zero slope).
std::array<double, kNumPlantParams> Theta() {
  PlantParams p;
  p.m_p = 29;
  p.c = 0.8;
  p.J = 0.03;
  p.I_B = 0.02;
  std::array<double, kNumPlantParams> theta{};
  for (int i = 0; i < kNumPlantParams; ++i) theta[i] = PlantParamAt(p, i);
  return theta;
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
  EquationErrorResidual r;
  r.s = {0.05, 0.3, -0.4, 0.2, 1.5, -6.0, 0.8, 25.0, 2.0};
  r.noise = {0.15, 0.3, 0.3, 0.0005};
  const ceres::AutoDiffCostFunction<EquationErrorResidual, 3, kNumPlantParams> autodiff(new EquationErrorResidual(r));
  const ceres::NumericDiffCostFunction<EquationErrorResidual, ceres::CENTRAL, 3, kNumPlantParams> numeric(
      new EquationErrorResidual(r));
  const std::array<double, kNumPlantParams> theta = Theta();
  ExpectSameJacobians(autodiff, numeric, {theta.data()}, 1e-6);
}

TEST(IdentifyResiduals, SegmentAutodiffMatchesFiniteDifferences) {
  const Job job = LoadJob(kSource + "/configs/identify.yaml");
  const LogData log = MakeSyntheticLog(job.plant, *job.gains, *job.FindScenario("excited"), *job.log);
  // Smooth losses only: Huber's kink defeats finite differences near it.
  for (LossType loss : {LossType::kNone, LossType::kCauchy}) {
    const SegmentResidual r{&log, 2000, 50, {0.005, 0.002, 0.01, 0.01}, {5e-5, 2e-5, 1e-4, 1e-4}, {loss, 2.0}};
    const ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, kShootSize, kShootSize, kNumPlantParams> autodiff(
        new SegmentResidual(r), r.num_residuals());
    const ceres::NumericDiffCostFunction<SegmentResidual, ceres::CENTRAL, ceres::DYNAMIC, kShootSize, kShootSize,
                                         kNumPlantParams>
        numeric(new SegmentResidual(r), ceres::TAKE_OWNERSHIP, r.num_residuals());
    const double z0[kShootSize] = {log.v[2000] + 0.01, log.alpha[2000], log.alpha_dot[2000], log.beta_dot[2000]};
    const double z1[kShootSize] = {log.v[2050], log.alpha[2050], log.alpha_dot[2050], log.beta_dot[2050]};
    const std::array<double, kNumPlantParams> theta = Theta();
    ExpectSameJacobians(autodiff, numeric, {z0, z1, theta.data()}, 1e-5);
  }
}

}  // namespace
}  // namespace twbmr
