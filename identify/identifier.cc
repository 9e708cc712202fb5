#include "identify/identifier.h"

#include <algorithm>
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
#include "identify/fit_statistics.h"
#include "identify/identify_problem.h"
#include "objectives/savitzky_golay.h"
#include "objectives/wheel_torques.h"

namespace twbmr {
namespace {

std::unique_ptr<ceres::LossFunction> MakeLoss(const IdentifySpec& spec) {
  switch (spec.loss) {
    case LossType::kHuber: return std::make_unique<ceres::HuberLoss>(spec.loss_scale);
    case LossType::kCauchy: return std::make_unique<ceres::CauchyLoss>(spec.loss_scale);
    default: return nullptr;
  }
}

// The wheel drive the fit's robot has: the job's motor, and its gearbox's
// friction where the job states one or the fit frees it.
DriveShape DriveShapeOf(const IdentifySpec& spec) {
  DriveShape d;
  d.motor = spec.motor.present;
  d.drive = spec.motor.drive;
  d.friction = spec.friction.coulomb > 0 ||
               std::any_of(spec.free.begin(), spec.free.end(), [](const FreeParameter& f) { return f.param == kFrictionCoulomb; });
  d.smoothing = spec.friction.smoothing;
  return d;
}

// A log tells the motor's stall torque and no-load speed apart from an
// ideal torque source only where the motors were at their voltage limit: a
// current loop gives the torque asked everywhere else. Far fewer rows than
// this at the fitted limit means the fit only pushed the limit up to the
// largest torque the log asks for.
constexpr int kMinRowsAtVoltageLimit = 50;

// The rows of the log at which a wheel's motor, as fitted, could not give
// the torque the lagged command asked at the logged wheel speeds.
int RowsAtVoltageLimit(const IdentifyProblem& b, const IdentifySpec& spec, const LogData& log) {
  const double* theta = b.theta;
  const double stall = theta[kMotorStall], slope = stall / theta[kMotorNoLoad];
  const PlantParams p = PlantFromArray(theta);
  int rows = 0;
  for (int k = 0; k < log.size(); ++k) {
    const auto [omega_L, omega_R] = WheelSpeeds(log.v[k] - theta[kBiasV], log.alpha_dot[k] - theta[kBiasAlphaDot],
                                                log.beta_dot[k] - theta[kBiasBetaDot], p.R, p.D);
    const double w1 = b.torques.w1[k], w2 = b.torques.w2[k];
    bool limited = false;
    for (const auto& [w, omega] : {std::pair{0.5 * (w1 - w2), omega_L}, std::pair{0.5 * (w1 + w2), omega_R}}) {
      limited = limited || (spec.motor.drive == MotorDrive::kCurrent ? CurrentDriveTorque(w, omega, stall, slope) != w
                                                                      : std::abs(w) > stall);
    }
    rows += limited;
  }
  return rows;
}

void CheckMotorLimitSeen(const IdentifyProblem& b, const IdentifySpec& spec, const LogData& log) {
  const bool motor_free = std::any_of(spec.free.begin(), spec.free.end(), [](const FreeParameter& f) {
    return f.param == kMotorStall || f.param == kMotorNoLoad;
  });
  if (!motor_free) return;
  const int rows = RowsAtVoltageLimit(b, spec, log);
  if (rows >= kMinRowsAtVoltageLimit) return;
  throw NotIdentifiable(fmt::format(
      "actuator.motor.stall_torque and no_load_speed are not identifiable from {}: the motors are at their voltage "
      "limit in {} of its {} rows as fitted (at least {} are needed); a log tells them apart only where the torque "
      "asked is more than the motor gives, at more than one wheel speed (docs/identification.md). Fix them at the "
      "datasheet's values, or log a run that drives the motors into their limit",
      log.file, rows, log.size(), kMinRowsAtVoltageLimit));
}

void InitProblem(IdentifyProblem* b, const PlantParams& nominal, const IdentifySpec& spec, const LogData& log) {
  for (int i = 0; i < kNumPlantParams; ++i) b->theta[i] = PlantParamAt(nominal, i);
  for (int i = 0; i < kNumBiases; ++i) b->theta[kBiasAlpha + i] = spec.bias[i];
  b->theta[kActuatorTau] = spec.time_constant;
  b->theta[kMotorStall] = spec.motor.stall_torque;
  b->theta[kMotorNoLoad] = spec.motor.no_load_speed;
  b->theta[kFrictionCoulomb] = spec.friction.coulomb;
  for (const FreeParameter& f : spec.free) b->theta[f.param] = f.initial;
  b->drive = DriveShapeOf(spec);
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
    // Every torque in the filter's window past the motor's unknown start.
    for (int k = FadedRow(log, first, last, spec.LongestLag()) + h; k + h < last; ++k) {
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

// Each stretch of the log without a gap, from where the motor's unknown
// start is forgotten, is cut into shooting segments of spec.segment seconds,
// chained by continuity, its last state observed.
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
    const int from = FadedRow(log, first, last, spec.LongestLag());  // past the motor's unknown start
    const int segments = (last - from - 1) / length;
    if (segments < 1) continue;
    stretches.push_back({from, segments, states});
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
      auto* r = new SegmentResidual{&log, &b->torques, &b->layout, s.first + i * length, length, {}, {}, loss, &b->drive};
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

}  // namespace

IdentifySpec StartedFrom(const IdentifySpec& spec, const IdentifyResult& fit) {
  IdentifySpec warm = spec;
  for (std::size_t i = 0; i < warm.free.size(); ++i) {
    const FreeParameter& f = warm.free[i];
    const double margin = 1e-3 * (f.upper - f.lower);
    warm.free[i].initial = std::clamp(fit.estimates[i].value, f.lower + margin, f.upper - margin);
  }
  return warm;
}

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
  res.motor = spec.motor;
  res.motor.stall_torque = b.theta[kMotorStall];
  res.motor.no_load_speed = b.theta[kMotorNoLoad];
  res.friction = spec.friction;
  res.friction.coulomb = b.theta[kFrictionCoulomb];
  for (const FreeParameter& f : spec.free) res.estimates.push_back({f.param, f.initial, b.theta[f.param], 0, false});
  // The solver's last evaluation may have been a step it refused.
  if (b.torques.tau != b.theta[kActuatorTau]) b.torques.Update(log, b.theta[kActuatorTau], b.sg.get());
  if (!statistics) {
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

  CheckMotorLimitSeen(b, spec, log);
  const Information info = EvaluateInformation(&b, spec);
  res.condition = CheckIdentifiable(spec, info.H, b.theta, &res);
  // Multiple shooting's residuals are white: scale ceres' covariance by the
  // reduced chi-square when the noise levels were understated. Equation
  // error's are filtered, hence correlated: a sandwich estimate instead.
  const int dof = std::max(1, res.residuals - static_cast<int>(spec.free.size()) -
                                  kShootSize * static_cast<int>(b.segment_states.size()));
  res.std_scale = std::sqrt(std::max(1.0, 2 * res.final_cost / dof));
  ComputeCovariance(&b, spec, info, &res);
  ConsiderFixedParameters(&b, spec, &res);
  LimitsAtBounds(&b, spec, &res);
  Summarise(b, info.residuals, &res);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}


}  // namespace twbmr
