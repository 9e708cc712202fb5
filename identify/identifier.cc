#include "identify/identifier.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <fmt/format.h>

#include "base/input_error.h"
#include "base/interrupt.h"
#include "base/progress.h"
#include "identify/fit.h"
#include "objectives/identify_residuals.h"
#include "objectives/savitzky_golay.h"
#include "objectives/wheel_torques.h"

namespace twbmr {
namespace {

// A relative eigenvalue of the scaled information matrix below this is a
// direction the equations cannot see at all (round-off level), as opposed to
// one the data merely excites poorly.
constexpr double kStructuralRcond = 1e-12;
// Relative standard deviations above this are reported as poorly determined.
constexpr double kPoorlyDetermined = 0.1;
// An RMS whitened residual above this many noise standard deviations is a
// misfit, not noise.
constexpr double kResidualsFar = 3;

std::unique_ptr<ceres::LossFunction> MakeLoss(const IdentifySpec& spec) {
  switch (spec.loss) {
    case LossType::kHuber: return std::make_unique<ceres::HuberLoss>(spec.loss_scale);
    case LossType::kCauchy: return std::make_unique<ceres::CauchyLoss>(spec.loss_scale);
    default: return nullptr;
  }
}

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

void InitProblem(IdentifyProblem* b, const PlantParams& nominal, const IdentifySpec& spec, const LogData& log) {
  for (int i = 0; i < kNumPlantParams; ++i) b->theta[i] = PlantParamAt(nominal, i);
  for (int i = 0; i < kNumBiases; ++i) b->theta[kBiasAlpha + i] = spec.bias[i];
  b->theta[kActuatorTau] = spec.time_constant;
  for (const FreeParameter& f : spec.free) b->theta[f.param] = f.initial;
  std::copy(b->theta, b->theta + kNumRobotParams, b->layout.fixed);
  b->layout.n = static_cast<int>(spec.free.size());
  b->block_size = b->layout.n <= kSmallBlock ? kSmallBlock : kNumRobotParams;
  for (int j = 0; j < b->layout.n; ++j) {
    b->layout.index[j] = spec.free[j].param;
    b->block[j] = spec.free[j].initial;
  }
  if (spec.method == IdentifyMethod::kEquationError) b->sg = std::make_unique<SavitzkyGolay>(spec.window, spec.order);
  b->torques.Update(log, b->theta[kActuatorTau], b->sg.get());
  b->torques.tau = b->theta[kActuatorTau];
  for (int j = 0; j < b->layout.n; ++j) {
    if (b->layout.index[j] != kActuatorTau) continue;
    b->lag_update = std::make_unique<LagUpdate>(&log, &b->block[j], b->sg.get(), &b->torques);
    b->options.evaluation_callback = b->lag_update.get();
  }
  b->options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  b->problem = std::make_unique<ceres::Problem>(b->options);
  b->loss = MakeLoss(spec);
}

void FreeTheta(IdentifyProblem* b, const IdentifySpec& spec) {
  std::vector<int> padding;
  for (int j = b->layout.n; j < b->block_size; ++j) padding.push_back(j);
  if (!padding.empty()) b->problem->SetManifold(b->block, new ceres::SubsetManifold(b->block_size, padding));
  for (int j = 0; j < b->layout.n; ++j) {
    b->problem->SetParameterLowerBound(b->block, j, spec.free[j].lower);
    b->problem->SetParameterUpperBound(b->block, j, spec.free[j].upper);
  }
}

void BuildEquationError(IdentifyProblem* b, const IdentifySpec& spec, const LogData& log) {
  const SavitzkyGolay& sg = *b->sg;
  const int h = sg.half();
  const double* sigma = spec.noise.sigma;
  const double dg = sg.DerivativeGain(log.Ts);
  const EquationNoise noise{sigma[kLogV] * dg, sigma[kLogAlphaDot] * dg, sigma[kLogBetaDot] * dg,
                            sigma[kLogAlpha] * sg.IntervalAverageGain()};
  // Whitened residuals are reported in units of their noise.
  b->channels = {"translation", "pitch", "yaw"};
  b->channel_sigma = {1.0, 1.0, 1.0};
  b->correlation_lags = 2 * h;
  b->blocks = {b->block};
  // The filter takes the median period for every sample: the clock's jitter
  // then enters as a small extra noise on the derivatives (docs/identification.md).
  for (const auto& [first, last] : log.segments) {
    for (int k = first + h; k + h < last; ++k) {
      EquationErrorResidual r;
      r.noise = noise;
      r.torques = &b->torques;
      r.layout = &b->layout;
      r.s = {sg.IntervalAverage(log.alpha, k), sg.IntervalAverage(log.v, k), sg.IntervalAverage(log.alpha_dot, k),
             sg.IntervalAverage(log.beta_dot, k), sg.Derivative(log.v, k, log.Ts), sg.Derivative(log.alpha_dot, k, log.Ts),
             sg.Derivative(log.beta_dot, k, log.Ts), k};
      ceres::CostFunction* cost = nullptr;
      if (b->block_size == kSmallBlock) {
        cost = new ceres::AutoDiffCostFunction<EquationErrorResidual, 3, kSmallBlock>(new EquationErrorResidual(r));
      } else {
        cost = new ceres::AutoDiffCostFunction<EquationErrorResidual, 3, kNumRobotParams>(new EquationErrorResidual(r));
      }
      b->residual_blocks.push_back(b->problem->AddResidualBlock(cost, b->loss.get(), b->block));
    }
  }
  if (b->residual_blocks.size() < kMinLogSamples / 2) {
    throw InputError(fmt::format("{}: {} samples in segments of at least {} are too few for a smoothing window of {}",
                                 log.file, b->residual_blocks.size(), spec.window, spec.window));
  }
}

// The fitted channels of row k less the biases the block starts from: a
// segment's initial state.
std::array<double, kShootSize> StartingState(const LogData& log, int k, const double* theta) {
  std::array<double, kShootSize> z;
  for (int c = 0; c < kShootSize; ++c) z[c] = LoggedShootingChannel(log, c, k) - theta[kShootBias[c]];
  return z;
}

// Each stretch of the log without a gap is cut into shooting segments of
// spec.segment seconds, chained by continuity, its last state observed.
void BuildMultipleShooting(IdentifyProblem* b, const IdentifySpec& spec, const LogData& log) {
  const int length = std::max(2, static_cast<int>(std::lround(spec.segment / log.Ts)));
  const double sigma[kShootSize] = {spec.noise.sigma[kLogV], spec.noise.sigma[kLogAlpha], spec.noise.sigma[kLogAlphaDot],
                                    spec.noise.sigma[kLogBetaDot]};
  b->channels = {kShootingNames[0], kShootingNames[1], kShootingNames[2], kShootingNames[3]};
  b->channel_sigma.assign(sigma, sigma + kShootSize);
  struct Stretch { int first, segments, state; };
  std::vector<Stretch> stretches;
  int states = 0;
  for (const auto& [first, last] : log.segments) {
    const int segments = (last - first - 1) / length;
    if (segments < 1) continue;
    stretches.push_back({first, segments, states});
    states += segments + 1;
  }
  if (stretches.empty()) throw InputError(fmt::format("{}: no stretch without a gap is as long as one segment of {} s", log.file, spec.segment));
  b->segment_states.resize(states);  // not resized again: residual blocks hold pointers into it
  const ScalarLoss loss{spec.loss, spec.loss_scale};
  b->blocks = {b->block};
  for (auto& z : b->segment_states) b->blocks.push_back(z.data());
  for (const Stretch& s : stretches) {
    for (int i = 0; i <= s.segments; ++i) b->segment_states[s.state + i] = StartingState(log, s.first + i * length, b->theta);
    for (int i = 0; i < s.segments; ++i) {
      auto* r = new SegmentResidual{&log, &b->torques, &b->layout, s.first + i * length, length, {}, {}, loss};
      for (int c = 0; c < kShootSize; ++c) {
        r->sigma[c] = sigma[c];
        r->continuity_sigma[c] = 0.01 * sigma[c];  // continuity is (nearly) a constraint
      }
      ceres::CostFunction* cost = nullptr;
      if (b->block_size == kSmallBlock) {
        cost = new ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, kShootSize, kShootSize, kSmallBlock>(
            r, r->num_residuals());
      } else {
        cost = new ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, kShootSize, kShootSize, kNumRobotParams>(
            r, r->num_residuals());
      }
      b->residual_blocks.push_back(b->problem->AddResidualBlock(cost, nullptr, b->segment_states[s.state + i].data(),
                                                                b->segment_states[s.state + i + 1].data(), b->block));
    }
    auto* last = new BoundaryResidual{};
    for (int c = 0; c < kShootSize; ++c) {
      last->y[c] = LoggedShootingChannel(log, c, s.first + s.segments * length);
      last->sigma[c] = sigma[c];
    }
    last->loss = loss;
    last->layout = &b->layout;
    ceres::CostFunction* cost = nullptr;
    if (b->block_size == kSmallBlock) {
      cost = new ceres::AutoDiffCostFunction<BoundaryResidual, kShootSize, kShootSize, kSmallBlock>(last);
    } else {
      cost = new ceres::AutoDiffCostFunction<BoundaryResidual, kShootSize, kShootSize, kNumRobotParams>(last);
    }
    b->residual_blocks.push_back(
        b->problem->AddResidualBlock(cost, nullptr, b->segment_states[s.state + s.segments].data(), b->block));
  }
}

// Shows each iteration's cost, and stops the solver at the next iteration
// after SIGINT or SIGTERM.
class IterationWatch : public ceres::IterationCallback {
 public:
  IterationWatch(bool progress, int max_iterations) : line_(progress, "identify", "iterations", max_iterations) {}
  ~IterationWatch() override { line_.Finish(); }
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (s.iteration > 0) line_.Count(s.cost);
    return Interrupted() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  ProgressLine line_;
};

ceres::Solver::Summary Solve(IdentifyProblem* b, const IdentifySpec& spec, bool progress, bool* interrupted) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = spec.method == IdentifyMethod::kEquationError ? ceres::DENSE_QR : ceres::SPARSE_NORMAL_CHOLESKY;
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) &&
      !ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    o.linear_solver_type = ceres::DENSE_QR;
  }
  o.max_num_iterations = spec.max_iterations;
  o.num_threads = 1;  // the same numbers on every machine
  o.logging_type = ceres::SILENT;
  o.function_tolerance = 1e-10;
  o.parameter_tolerance = 1e-10;
  IterationWatch callback(progress, spec.max_iterations);
  o.callbacks.push_back(&callback);
  ceres::Solver::Summary summary;
  ceres::Solve(o, b->problem.get(), &summary);
  *interrupted = Interrupted();
  return summary;
}

// What the Jacobian at the solution says about the free plant parameters.
struct Information {
  Eigen::MatrixXd H;     // J'J reduced onto the free parameters (segment states eliminated)
  Eigen::MatrixXd score_covariance;  // HAC estimate of the score covariance (equation error), else empty
  std::vector<double> residuals;
};

// Newey-West estimate of cov(sum_k g_k), g_k = J_k' r_k the score of residual
// block k: the smoothing filter correlates neighbouring samples' residuals, so
// the plain J'J underestimates the spread of the estimates.
Eigen::MatrixXd NeweyWestScoreCovariance(const ceres::CRSMatrix& J, const std::vector<double>& r, int rows_per_block, int n_free, int lags) {
  const int blocks = J.num_rows / rows_per_block;
  std::vector<Eigen::VectorXd> g(blocks, Eigen::VectorXd::Zero(n_free));
  for (int row = 0; row < J.num_rows; ++row) {
    for (int i = J.rows[row]; i < J.rows[row + 1]; ++i) {
      if (J.cols[i] < n_free) g[row / rows_per_block][J.cols[i]] += J.values[i] * r[row];
    }
  }
  Eigen::MatrixXd score_covariance = Eigen::MatrixXd::Zero(n_free, n_free);
  for (int lag = 0; lag <= lags; ++lag) {
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(n_free, n_free);
    for (int k = lag; k < blocks; ++k) acc += g[k] * g[k - lag].transpose();
    const double w = 1.0 - static_cast<double>(lag) / (lags + 1);
    score_covariance += lag == 0 ? acc : w * (acc + acc.transpose());
  }
  return score_covariance;
}

// J'J of the whitened problem over all parameter blocks (tangent space,
// theta's free entries first), reduced onto the free plant parameters by
// eliminating the segment states (a Schur complement).
Information EvaluateInformation(IdentifyProblem* b, const IdentifySpec& spec) {
  const int n_free = static_cast<int>(spec.free.size());
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks.assign(b->blocks.begin(), b->blocks.end());
  eo.residual_blocks = b->residual_blocks;
  eo.num_threads = 1;
  ceres::CRSMatrix J;
  double cost = 0;
  Information info;
  b->problem->Evaluate(eo, &cost, &info.residuals, nullptr, &J);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(J.num_cols, J.num_cols);
  for (int row = 0; row < J.num_rows; ++row) {
    for (int i = J.rows[row]; i < J.rows[row + 1]; ++i) {
      for (int j = J.rows[row]; j < J.rows[row + 1]; ++j) H(J.cols[i], J.cols[j]) += J.values[i] * J.values[j];
    }
  }
  if (spec.method == IdentifyMethod::kEquationError) {
    info.score_covariance = NeweyWestScoreCovariance(J, info.residuals, static_cast<int>(b->channels.size()), n_free, b->correlation_lags);
  }
  const int n_other = J.num_cols - n_free;
  if (n_other == 0) {
    info.H = H;
    return info;
  }
  const Eigen::MatrixXd Hss = H.bottomRightCorner(n_other, n_other);
  const Eigen::MatrixXd Hst = H.bottomLeftCorner(n_other, n_free);
  info.H = H.topLeftCorner(n_free, n_free) - Hst.transpose() * Hss.ldlt().solve(Hst);
  return info;
}

// "I_A, I_C and K in proportion 1 : 1 : -0.5": a direction in parameter space.
std::string Combination(const IdentifySpec& spec, const Eigen::VectorXd& direction) {
  std::vector<std::string> names, parts;
  for (std::size_t i = 0; i < spec.free.size(); ++i) {
    const double a = direction[static_cast<int>(i)];
    if (std::abs(a) < 1e-3) continue;
    names.push_back(RobotParamName(spec.free[i].param));
    parts.push_back(fmt::format("{:.3g}", a));
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return names.size() == 1 ? list : list + " in proportion " + fmt::format("{}", fmt::join(parts, " : "));
}

// Index of the first entry of d that is not negligible (to normalise by it).
int FirstSignificant(const Eigen::VectorXd& d) {
  const double big = d.cwiseAbs().maxCoeff();
  for (int i = 0; i < d.size(); ++i) {
    if (std::abs(d[i]) > 1e-3 * big) return i;
  }
  return 0;
}

bool AtBound(const FreeParameter& f, double value) {
  return value <= f.lower + 1e-9 * (f.upper - f.lower) || value >= f.upper - 1e-9 * (f.upper - f.lower);
}

// Throws NotIdentifiable for a direction the fit cannot see; returns the
// condition number of the Jacobian in relative units. A lag the fit drove
// to the ideal actuator is not asked about: its derivative vanishes there
// by construction, and Summarise says it ended at its bound.
double CheckIdentifiable(const IdentifySpec& all, const Eigen::MatrixXd& H_all, const double* theta, IdentifyResult* res) {
  IdentifySpec spec = all;
  spec.free.clear();
  std::vector<int> inside;
  for (std::size_t i = 0; i < all.free.size(); ++i) {
    if (all.free[i].param == kActuatorTau && theta[kActuatorTau] <= kIdealLag) continue;
    inside.push_back(static_cast<int>(i));
    spec.free.push_back(all.free[i]);
  }
  const int n = static_cast<int>(spec.free.size());
  if (n == 0) return 1;
  Eigen::MatrixXd H(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) H(i, j) = H_all(inside[i], inside[j]);
  }
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) {
    const FreeParameter& f = spec.free[i];
    scale[i] = std::max(std::abs(theta[f.param]), 1e-3 * (f.upper - f.lower));
  }
  const Eigen::MatrixXd Hs = scale.asDiagonal() * H * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Hs);
  const Eigen::VectorXd lambda = eig.eigenvalues();  // ascending
  const double lmax = std::max(lambda[n - 1], 1e-300);
  std::string problems;
  for (int i = 0; i < n; ++i) {
    if (lambda[i] > kStructuralRcond * lmax) break;
    Eigen::VectorXd d = scale.asDiagonal() * eig.eigenvectors().col(i);
    d /= d[FirstSignificant(d)];
    problems += fmt::format("{}changing {} leaves the fit unchanged", problems.empty() ? "" : "; ", Combination(spec, d));
  }
  if (!problems.empty()) {
    throw NotIdentifiable("the free parameters are not identifiable together: " + problems +
                          " (free fewer of them, or fix one of each combination at a measured value)");
  }
  const double condition = std::sqrt(lmax / std::max(lambda[0], 1e-300));
  if (condition > 1e4) {
    Eigen::VectorXd d = scale.asDiagonal() * eig.eigenvectors().col(0);
    d /= d[FirstSignificant(d)];
    res->warnings.push_back(fmt::format("the log excites {} only weakly (condition {:.3g} in relative units): "
                                        "add excitation or fix one of these parameters",
                                        Combination(spec, d), condition));
  }
  return condition;
}

void ComputeCovariance(IdentifyProblem* b, const IdentifySpec& spec, const Information& info, IdentifyResult* res) {
  ceres::Covariance::Options co;
  co.num_threads = 1;
  co.algorithm_type = ceres::SPARSE_QR;
  res->covariance = "sparse_qr";
  std::vector<std::pair<const double*, const double*>> blocks = {{b->block, b->block}};
  auto cov = std::make_unique<ceres::Covariance>(co);
  if (!cov->Compute(blocks, b->problem.get())) {
    // Rank-deficient Jacobian: the SVD gives a pseudo-inverse instead.
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    res->covariance = "dense_svd";
    cov = std::make_unique<ceres::Covariance>(co);
    if (!cov->Compute(blocks, b->problem.get())) throw NotIdentifiable("the covariance of the estimates cannot be computed");
  }
  double full[kNumRobotParams * kNumRobotParams];
  cov->GetCovarianceBlock(b->block, b->block, full);
  const int n = static_cast<int>(spec.free.size());
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c(i, j) = full[i * b->block_size + j];
  }
  if (info.score_covariance.size() > 0) {
    c = c * info.score_covariance * c;  // sandwich: (J'J)^-1 cov(score) (J'J)^-1
    res->covariance += "+newey_west";
  } else {
    c *= res->std_scale * res->std_scale;
  }
  res->correlation.resize(n, n);
  for (int i = 0; i < n; ++i) {
    res->estimates[i].std_dev = std::sqrt(std::max(0.0, c(i, i)));
    for (int j = 0; j < n; ++j) {
      const double d = std::sqrt(c(i, i) * c(j, j));
      res->correlation(i, j) = d > 0 ? c(i, j) / d : (i == j ? 1.0 : 0.0);
    }
  }
}

// Residuals far above the stated noise: the model does not describe the
// log, and the commonest reason is a column in other units than it is read in.
void CheckResiduals(const IdentifyResult& r, std::vector<std::string>* warnings) {
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    const double ratio = r.rms_whitened[c];
    if (ratio <= kResidualsFar) continue;
    warnings->push_back(fmt::format("the fit leaves {} residuals {:.3g} times the stated noise: check that column's unit "
                                    "and scale (degrees read as radians?), the noise levels, and that the log is of this robot",
                                    r.channels[c], ratio));
  }
}

void Summarise(const IdentifyProblem& b, const IdentifySpec& spec, const std::vector<double>& r, IdentifyResult* res) {
  const int channels = static_cast<int>(b.channels.size());
  res->channels = b.channels;
  res->rms.assign(channels, 0.0);
  const int n = static_cast<int>(r.size()) / channels;
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < channels; ++c) res->rms[c] += r[k * channels + c] * r[k * channels + c];
  }
  res->rms_whitened.resize(channels);
  for (int c = 0; c < channels; ++c) {
    res->rms_whitened[c] = std::sqrt(res->rms[c] / n);
    res->rms[c] = res->rms_whitened[c] * b.channel_sigma[c];
  }
  for (ParameterEstimate& e : res->estimates) {
    const std::string name = RobotParamName(e.param);
    const FreeParameter& f = *std::find_if(spec.free.begin(), spec.free.end(), [&](const FreeParameter& x) { return x.param == e.param; });
    e.at_bound = AtBound(f, e.value);
    if (e.at_bound) res->warnings.push_back(fmt::format("{} ended at a bound ({}): its std means little; widen the bounds", name, e.value));
    const double rel = e.std_dev / std::max(std::abs(e.value), 1e-300);
    const bool bias = e.param >= kBiasAlpha && e.param < kActuatorTau;  // near 0 by nature: its std is what counts
    if (rel > kPoorlyDetermined && !bias) {
      res->warnings.push_back(fmt::format("{} is poorly determined: {:.4g} +- {:.2g} ({})", name, e.value, e.std_dev, e.RelativeStd()));
    }
  }
}

}  // namespace

std::string ParameterEstimate::RelativeStd() const {
  if (!(std_dev < std::abs(value))) return "> 100 %";
  return fmt::format("{:.2g} %", 100 * std_dev / std::abs(value));
}

IdentifyResult FitAtDelay(const PlantParams& nominal, const IdentifySpec& spec, const LogData& log, bool progress,
                          bool statistics) {
  static std::once_flag glog_ready;  // Ceres logs through glog, which wants one initialisation
  std::call_once(glog_ready, [] { google::InitGoogleLogging("twbmr"); });
  const auto t0 = std::chrono::steady_clock::now();
  IdentifyProblem b;
  InitProblem(&b, nominal, spec, log);
  if (spec.method == IdentifyMethod::kEquationError) {
    BuildEquationError(&b, spec, log);
  } else {
    BuildMultipleShooting(&b, spec, log);
  }
  FreeTheta(&b, spec);

  IdentifyResult res;
  res.method = spec.method;
  const ceres::Solver::Summary summary = Solve(&b, spec, progress, &res.interrupted);
  res.iterations = static_cast<int>(summary.iterations.size()) - 1;
  res.termination = ceres::TerminationTypeToString(summary.termination_type);
  res.initial_cost = summary.initial_cost;
  res.final_cost = summary.final_cost;
  res.residuals = summary.num_residuals;
  for (int j = 0; j < b.layout.n; ++j) b.theta[b.layout.index[j]] = b.block[j];
  res.plant = PlantFromArray(b.theta);
  for (int i = 0; i < kNumBiases; ++i) res.bias[i] = b.theta[kBiasAlpha + i];
  res.time_constant = b.theta[kActuatorTau];
  for (const FreeParameter& f : spec.free) res.estimates.push_back({f.param, f.initial, b.theta[f.param], 0, false});
  // The solver's last evaluation may have been a step it refused.
  if (b.torques.tau != b.theta[kActuatorTau]) b.torques.Update(log, b.theta[kActuatorTau], b.sg.get());
  if (!statistics) {
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

  const Information info = EvaluateInformation(&b, spec);
  res.condition = CheckIdentifiable(spec, info.H, b.theta, &res);
  // Multiple shooting's residuals are white: scale ceres' covariance by the
  // reduced chi-square when the noise levels were understated. Equation
  // error's are filtered, hence correlated: a sandwich estimate instead.
  const int dof = std::max(1, res.residuals - static_cast<int>(spec.free.size()) -
                                  kShootSize * static_cast<int>(b.segment_states.size()));
  res.std_scale = std::sqrt(std::max(1.0, 2 * res.final_cost / dof));
  ComputeCovariance(&b, spec, info, &res);
  Summarise(b, spec, info.residuals, &res);
  CheckResiduals(res, &res.warnings);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}


}  // namespace twbmr
