// Residuals of the two identification methods, templated for ceres' automatic
// differentiation. The plant parameters are one block of all twelve, in the
// order of kPlantParamNames; those not free are held by a SubsetManifold.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/plant_model.h"
#include "core/rk4.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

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
  double alpha, v, alpha_dot, beta_dot;       // smoothed states
  double v_dot, alpha_ddot, beta_ddot;        // their derivatives
  double u1, u2;                              // held torque sums seen by the derivatives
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

  template <typename T>
  bool operator()(const T* theta, T* r) const {
    using std::cos;
    using std::sqrt;
    const PlantParamsT<T> p = PlantFromArray(theta);
    const Mechanics<T> m = ComputeMechanics(p, T(s.alpha), T(s.v), T(s.alpha_dot), T(s.beta_dot));
    const T e1 = m.a11 * T(s.v_dot) + m.a12 * T(s.alpha_ddot) + m.n1 - T(s.u1) / p.R;
    const T e2 = m.a12 * T(s.v_dot) + m.a22 * T(s.alpha_ddot) + m.n2 + T(s.u1);
    const T e3 = m.a33 * T(s.beta_ddot) + m.n3 - p.D / (T(2) * p.R) * T(s.u2);
    // Covariance of (e1, e2): M diag(var v_dot, var alpha_ddot) M plus gravity.
    const T vv = T(noise.v_dot * noise.v_dot), aa = T(noise.alpha_ddot * noise.alpha_ddot);
    const T grav = p.m_p * p.g * p.L * cos(T(s.alpha)) * T(noise.alpha);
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

// Where each fitted channel sits in the plant's state.
inline constexpr int kShootStateIndex[kShootSize] = {kV, kAlpha, kAlphaDot, kBetaDot};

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

// Output error of one segment of multiple shooting: from its free initial
// state z0, simulate samples k0 .. k0 + length with the logged torques; the
// residuals are the whitened misfits of samples k0 .. k0 + length - 1 and the
// continuity defect against the next segment's initial state z1.
struct SegmentResidual {
  const LogData* log;
  int k0, length;
  double sigma[kShootSize];
  double continuity_sigma[kShootSize];
  ScalarLoss loss;

  int num_residuals() const { return kShootSize * (length + 1); }

  template <typename T>
  bool operator()(const T* z0, const T* z1, const T* theta, T* r) const {
    const PlantParamsT<T> p = PlantFromArray(theta);
    StateT<T> s = ShootingState(z0);
    for (int m = 0; m < length; ++m) {
      const int k = k0 + m;
      for (int c = 0; c < kShootSize; ++c) {
        r[kShootSize * m + c] = loss((s[kShootStateIndex[c]] - T(LoggedShootingChannel(*log, c, k))) / T(sigma[c]));
      }
      s = Rk4Step(p, s, 0.0, log->Ts, HeldInputs<T>{T(log->u1(k)), T(log->u2(k))});
    }
    for (int c = 0; c < kShootSize; ++c) {
      r[kShootSize * length + c] = (s[kShootStateIndex[c]] - z1[c]) / T(continuity_sigma[c]);
    }
    return true;
  }
};

// The last boundary state is observed too.
struct BoundaryResidual {
  double y[kShootSize];
  double sigma[kShootSize];
  ScalarLoss loss;

  template <typename T>
  bool operator()(const T* z, T* r) const {
    for (int c = 0; c < kShootSize; ++c) r[c] = loss((z[c] - T(y[c])) / T(sigma[c]));
    return true;
  }
};

}  // namespace twbmr
