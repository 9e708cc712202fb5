// Residuals of the two identification methods, templated for ceres' automatic
// differentiation. The robot's parameters are one block of all of them, in
// the order of core/robot_parameters.h (the plant's twelve, the sensor
// biases, the actuator's lag); those not free are held by a SubsetManifold.
#pragma once

#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ceres/jet.h>

#include "core/actuator.h"
#include "core/plant_model.h"
#include "core/rk4.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"
#include "objectives/wheel_torques.h"

namespace twbmr {

inline double ValueOf(double x) { return x; }
template <typename T, int N>
double ValueOf(const ceres::Jet<T, N>& x) {
  return x.a;
}

// A quantity the cache holds at the lag tau0, as a function of the block's
// tau: value + (tau - tau0) d/dtau, exact to first order, which is all the
// Jacobian asks for.
template <typename T>
T AtLag(double value, double derivative, const T& tau, double tau0) {
  return T(value) + (tau - T(tau0)) * derivative;
}

// The solver's parameter block holds the free parameters only, so that the
// automatic derivatives carry as few directions as there are unknowns:
// entries 0 .. n-1 are the free parameters in order, any further ones
// padding held constant; every other robot parameter is a constant here.
struct BlockLayout {
  int n = 0;
  int index[kNumRobotParams] = {};   // the robot parameter of block entry j < n
  double fixed[kNumRobotParams] = {};  // each robot parameter's value where it is not free

  template <typename T>
  void Expand(const T* block, T* theta) const {
    for (int i = 0; i < kNumRobotParams; ++i) theta[i] = T(fixed[i]);
    for (int j = 0; j < n; ++j) theta[index[j]] = block[j];
  }
};
// Block sizes compiled: this one for up to its count of free parameters,
// else kNumRobotParams.
inline constexpr int kSmallBlock = 8;

// The plant's part of the robot parameters.
template <typename T>
PlantParamsT<T> PlantFromArray(const T* theta) {
  PlantParamsT<T> p;
  for (int i = 0; i < kNumPlantParams; ++i) PlantParamAt(p, i) = theta[i];
  return p;
}

// A robust loss applied per scalar residual inside a cost function (so that a
// residual block of many samples still down-weights single outliers):
// r -> sign(r) sqrt(rho(r^2)), which leaves sum rho(r_i^2) as the cost.
struct ScalarLoss {
  LossType type = LossType::kNone;
  double scale = 1;

  template <typename T>
  T operator()(const T& r) const {
    using std::abs;
    using std::log;
    using std::sqrt;
    if (type == LossType::kHuber) {
      const T a = abs(r);
      if (a <= T(scale)) return r;
      const T out = sqrt(T(2 * scale) * a - T(scale * scale));
      return r < T(0) ? -out : out;
    }
    if (type == LossType::kCauchy) {
      const T z = r * r / T(scale * scale);
      // sqrt(log(1+z)/z) -> 1 as z -> 0; the series keeps jets finite at r = 0.
      const T factor = z < T(1e-8) ? T(1) - z / T(4) : sqrt(log(T(1) + z) / z);
      return r * factor;
    }
    return r;
  }
};

// Equation error: the three equations of docs/model.md §1 at one sample, with
// accelerations and held torques from the smoothing differentiator.
struct EquationSample {
  double alpha, v, alpha_dot, beta_dot;       // smoothed readings
  double v_dot, alpha_ddot, beta_ddot;        // their derivatives
  int k = 0;                                  // the sample, where the wheel torques' cache holds u1, u2
};

// Standard deviations of the noise the filter leaves on its outputs.
struct EquationNoise {
  double v_dot, alpha_ddot, beta_ddot;  // from the differentiated rates
  double alpha;                         // of the smoothed tilt (through gravity)
};

// The residuals are whitened by their own covariance, which depends on the
// parameters: the noisy accelerations are multiplied by the inertias. Leaving
// that dependence out (fixed weights) biases the inertias towards zero, badly
// so in closed loop, where the balanced body keeps the regressor of m_p small
// (errors in variables); with it, the cost is the profile likelihood of the
// linear errors-in-variables model, whose minimiser is consistent.
struct EquationErrorResidual {
  EquationSample s;
  EquationNoise noise;
  const WheelTorques* torques;  // the filtered torques at the block's current lag
  const BlockLayout* layout;

  template <typename T>
  bool operator()(const T* block, T* r) const {
    using std::cos;
    using std::sqrt;
    T theta[kNumRobotParams];
    layout->Expand(block, theta);
    const PlantParamsT<T> p = PlantFromArray(theta);
    // A constant bias leaves the derivatives alone and shifts the smoothed readings.
    const T alpha = T(s.alpha) - theta[kBiasAlpha], v = T(s.v) - theta[kBiasV];
    const T alpha_dot = T(s.alpha_dot) - theta[kBiasAlphaDot], beta_dot = T(s.beta_dot) - theta[kBiasBetaDot];
    const T& tau = theta[kActuatorTau];
    const T u1 = AtLag(torques->filtered1[s.k], torques->dfiltered1[s.k], tau, torques->tau);
    const T u2 = AtLag(torques->filtered2[s.k], torques->dfiltered2[s.k], tau, torques->tau);
    const Mechanics<T> m = ComputeMechanics(p, alpha, v, alpha_dot, beta_dot);
    const T e1 = m.a11 * T(s.v_dot) + m.a12 * T(s.alpha_ddot) + m.n1 - u1 / p.R;
    const T e2 = m.a12 * T(s.v_dot) + m.a22 * T(s.alpha_ddot) + m.n2 + u1;
    const T e3 = m.a33 * T(s.beta_ddot) + m.n3 - p.D / (T(2) * p.R) * u2;
    // Covariance of (e1, e2): M diag(var v_dot, var alpha_ddot) M plus gravity.
    const T vv = T(noise.v_dot * noise.v_dot), aa = T(noise.alpha_ddot * noise.alpha_ddot);
    const T grav = p.m_p * p.g * p.L * cos(alpha) * T(noise.alpha);
    const T s11 = m.a11 * m.a11 * vv + m.a12 * m.a12 * aa;
    const T s12 = m.a11 * m.a12 * vv + m.a12 * m.a22 * aa;
    const T s22 = m.a12 * m.a12 * vv + m.a22 * m.a22 * aa + grav * grav;
    const T l11 = sqrt(s11);
    const T l21 = s12 / l11;
    const T l22 = sqrt(s22 - l21 * l21);
    r[0] = e1 / l11;
    r[1] = (e2 - l21 * r[0]) / l22;
    r[2] = e3 / (m.a33 * T(noise.beta_ddot));
    return true;
  }
};

// The states the dynamics depend on, the ones multiple shooting fits.
enum ShootingChannel : int { kShootV = 0, kShootAlpha, kShootAlphaDot, kShootBetaDot, kShootSize };
inline constexpr const char* kShootingNames[kShootSize] = {"v", "alpha", "alpha_dot", "beta_dot"};

// Where each fitted channel sits in the plant's state, and its bias in the block.
inline constexpr int kShootStateIndex[kShootSize] = {kV, kAlpha, kAlphaDot, kBetaDot};
inline constexpr int kShootBias[kShootSize] = {kBiasV, kBiasAlpha, kBiasAlphaDot, kBiasBetaDot};

// The plant state of a segment's fitted channels; the pose (x, y, beta) is
// left at 0, since the dynamics of these channels do not depend on it.
template <typename T>
StateT<T> ShootingState(const T* z) {
  StateT<T> s = StateT<T>::Constant(T(0));
  for (int c = 0; c < kShootSize; ++c) s[kShootStateIndex[c]] = z[c];
  return s;
}

inline double LoggedShootingChannel(const LogData& log, int c, int k) {
  switch (c) {
    case kShootV: return log.v[k];
    case kShootAlpha: return log.alpha[k];
    case kShootAlphaDot: return log.alpha_dot[k];
    default: return log.beta_dot[k];
  }
}

// The torques the wheels receive over one sample period of length h through
// the actuator's lag (docs/model.md §12), from w at the sample time t_k:
// w(t) = u + (w - u) exp(-(t - t_k) / tau); tau = 0 holds u. RK4 asks at
// t_k, t_k + h/2 and t_k + h only, so one exponential serves a step.
template <typename T>
struct LaggedInputs {
  T u1, u2, w1, w2;
  double t_k, h;
  bool ideal;
  T half;  // exp(-h / (2 tau))

  LaggedInputs(const T& u1_, const T& u2_, const T& w1_, const T& w2_, const T& tau, double t_k_, double h_, bool ideal_)
      : u1(u1_), u2(u2_), w1(w1_), w2(w2_), t_k(t_k_), h(h_), ideal(ideal_), half(T(0)) {
    if (!ideal) half = LagDecay(0.5 * h, tau);
  }
  // exp(-h / tau), the decay over the whole period.
  T Full() const { return half * half; }
  // w at the period's end: the next period's start.
  std::pair<T, T> End() const {
    if (ideal) return {u1, u2};
    const T e = Full();
    return {Lagged(w1, u1, e), Lagged(w2, u2, e)};
  }

  std::pair<T, T> operator()(double t) const {
    if (ideal) return {u1, u2};
    const int stage = HalfStepsAfterSample(t - t_k, 0.5 * h);
    if (stage == 0) return {w1, w2};
    const T e = stage == 1 ? half : Full();
    return {Lagged(w1, u1, e), Lagged(w2, u2, e)};
  }
};

// Which parts of a wheel drive the fit's robot has (docs/model.md §13);
// their parameters are robot parameters, in the block or held.
struct DriveShape {
  bool motor = false;
  MotorDrive drive = MotorDrive::kCurrent;
  bool friction = false;
  double smoothing = 0.05;

  bool any() const { return motor || friction; }
  template <typename T>
  WheelDriveT<T> Of(const T* theta) const {
    return {motor, drive, theta[kMotorStall], theta[kMotorNoLoad], friction ? theta[kFrictionCoulomb] : T(0), smoothing};
  }
};

// The lagged torques through the wheel drives, at each RK4 stage's state.
template <typename T>
struct DrivenInputs {
  const LaggedInputs<T>& lagged;
  const PlantParamsT<T>& p;
  WheelDriveT<T> drive;

  std::pair<T, T> operator()(const StateT<T>& x, double t) const {
    const auto [w1, w2] = lagged(t);
    const auto [omega_L, omega_R] = WheelSpeeds(x[kV], x[kAlphaDot], x[kBetaDot], p.R, p.D);
    return DrivenTorques(w1, w2, omega_L, omega_R, drive);
  }
};

// One period of the plant from s under the logged torques, through the lag
// and, where the robot has them (shape, or nullptr for none), its wheel drives.
template <typename T>
StateT<T> StepOnLog(const PlantParamsT<T>& p, const StateT<T>& s, const LaggedInputs<T>& inputs, const DriveShape* shape,
                    const T* theta, double t_k, double h) {
  if (!shape || !shape->any()) return Rk4Step(p, s, t_k, h, inputs);
  return Rk4Step(p, s, t_k, h, DrivenInputs<T>{inputs, p, shape->Of(theta)});
}

// Output error of one segment of multiple shooting: from its free initial
// state z0, simulate samples k0 .. k0 + length with the logged torques
// through the lag, each over its own sample period; the residuals are the
// whitened misfits of the readings (state plus bias) of samples k0 .. k0 +
// length - 1 and the continuity defect against the next segment's initial
// state z1.
struct SegmentResidual {
  const LogData* log;
  const WheelTorques* torques;
  const BlockLayout* layout;
  int k0, length;
  double sigma[kShootSize];
  double continuity_sigma[kShootSize];
  ScalarLoss loss;
  const DriveShape* drive = nullptr;  // none: the lagged torques reach the plant

  int num_residuals() const { return kShootSize * (length + 1); }

  template <typename T>
  bool operator()(const T* z0, const T* z1, const T* block, T* r) const {
    T theta[kNumRobotParams];
    layout->Expand(block, theta);
    const PlantParamsT<T> p = PlantFromArray(theta);
    StateT<T> s = ShootingState(z0);
    const T& tau = theta[kActuatorTau];
    const bool ideal = ValueOf(tau) <= kIdealLag;
    T w1 = AtLag(torques->w1[k0], torques->dw1[k0], tau, torques->tau);
    T w2 = AtLag(torques->w2[k0], torques->dw2[k0], tau, torques->tau);
    for (int m = 0; m < length; ++m) {
      const int k = k0 + m;
      for (int c = 0; c < kShootSize; ++c) {
        const T reading = s[kShootStateIndex[c]] + theta[kShootBias[c]];
        r[kShootSize * m + c] = loss((reading - T(LoggedShootingChannel(*log, c, k))) / T(sigma[c]));
      }
      const T u1(log->u1(k)), u2(log->u2(k));
      const LaggedInputs<T> inputs(u1, u2, w1, w2, tau, log->t[k], log->h(k), ideal);
      s = StepOnLog(p, s, inputs, drive, theta, log->t[k], log->h(k));
      std::tie(w1, w2) = inputs.End();
    }
    for (int c = 0; c < kShootSize; ++c) {
      r[kShootSize * length + c] = (s[kShootStateIndex[c]] - z1[c]) / T(continuity_sigma[c]);
    }
    return true;
  }
};

// The last boundary state of a stretch of the log is observed too.
struct BoundaryResidual {
  double y[kShootSize];
  double sigma[kShootSize];
  ScalarLoss loss;
  const BlockLayout* layout;

  template <typename T>
  bool operator()(const T* z, const T* block, T* r) const {
    T theta[kNumRobotParams];
    layout->Expand(block, theta);
    for (int c = 0; c < kShootSize; ++c) r[c] = loss((z[c] + theta[kShootBias[c]] - T(y[c])) / T(sigma[c]));
    return true;
  }
};

}  // namespace twbmr
