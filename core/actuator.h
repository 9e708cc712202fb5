// The actuator between the controller's commands and the plant (docs/model.md
// §12, §13): the motor's first-order lag, the motor on its battery (a stall
// torque that falls with speed, driven by a current loop or a plain duty) and
// the gearbox's Coulomb friction. Each rule is written once, for every scalar
// the model is computed in (double, ceres::Jet for identification, a lane
// vector for the batched loop).
#pragma once

#include <cmath>
#include <utility>

namespace twbmr {

// The lag: over [t_k, t_k+1) the plant receives, on u1 and u2 alike,
//   w(t) = u_k + (w_k - u_k) exp(-(t - t_k) / tau),   w_0 = 0,
// evaluated at every RK4 stage time; tau <= kIdealLag is the ideal
// actuator, w = u_k.
// A time constant at or below this is the ideal actuator, in the simulator
// and in identification alike: the lag's decay over a sample is then 0 to
// double precision, and its derivatives, which identification needs,
// underflow.
inline constexpr double kIdealLag = 1e-7;

// The decay exp(-s / tau) a time s after the sample,
template <class T>
T LagDecay(double s, const T& tau) {
  using std::exp;
  return exp(T(-s) / tau);
}

// and the torque received there, from w at the sample towards the held
// command u.
template <class T>
T Lagged(const T& w, const T& u, const T& decay) {
  return u + (w - u) * decay;
}

// RK4 asks for the torques at the sample, half a step after it and a step
// after it (per substep): a time s after the sample is this many half steps.
inline int HalfStepsAfterSample(double s, double half_step) { return static_cast<int>(std::lround(s / half_step)); }

// How the motor's driver turns a torque into a voltage.
enum class MotorDrive {
  kCurrent,  // a current loop: it compensates the back-EMF while the battery's voltage lasts
  kVoltage,  // a duty proportional to the torque: nothing compensates the back-EMF
};

// A DC motor on a battery, seen at the wheel.
struct MotorModel {
  bool present = false;
  double stall_torque = 0;   // N m at zero speed and full voltage
  double no_load_speed = 0;  // rad/s of the wheel relative to the body, no load, full voltage
  MotorDrive drive = MotorDrive::kCurrent;
};

// Coulomb friction of each gearbox, smoothed by tanh.
struct FrictionModel {
  double coulomb = 0;      // N m per wheel; 0: none
  double smoothing = 0.05;  // rad/s
};

struct ActuatorModel {
  double time_constant = 0;  // s; at most kIdealLag: ideal
  MotorModel motor;
  FrictionModel friction;
};

// Each motor's shaft speed relative to the body, at the wheel (rad/s), in a
// state of speed v, pitch rate alpha_dot and yaw rate beta_dot, for wheels of
// radius R a track D apart: {omega_L, omega_R}.
template <class T>
std::pair<T, T> WheelSpeeds(const T& v, const T& alpha_dot, const T& beta_dot, const T& R, const T& D) {
  const T turn = T(0.5) * D * beta_dot;
  return {(v - turn) / R - alpha_dot, (v + turn) / R - alpha_dot};
}

// x clamped to [lo, hi] (lane vectors have their own, beside them).
template <class T>
T ClampTorque(const T& x, const T& lo, const T& hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

// The torque a current-driven motor gives for the torque w asked at speed
// omega: w while the battery can drive the current, else the most it can,
// T_s - k omega or -T_s - k omega with k = T_s / w_0.
template <class T>
T CurrentDriveTorque(const T& w, const T& omega, const T& stall, const T& slope) {
  const T back_emf = slope * omega;
  return ClampTorque(w, -stall - back_emf, stall - back_emf);
}

// The torque a voltage-driven motor gives: the duty w / T_s (clamped to the
// battery) times the stall torque, less the back-EMF's k omega.
template <class T>
T VoltageDriveTorque(const T& w, const T& omega, const T& stall, const T& slope) {
  return stall * ClampTorque(w / stall, T(-1.0), T(1.0)) - slope * omega;
}

// The gearbox's Coulomb friction against a wheel turning at omega.
template <class T>
T CoulombFriction(const T& omega, const T& coulomb, const T& smoothing) {
  using std::tanh;
  return coulomb * tanh(omega / smoothing);
}

// A robot's two wheel drives as identification fits them: the motor's and
// the gearbox's parameters in the scalar the fit differentiates.
template <class T>
struct WheelDriveT {
  bool motor = false;
  MotorDrive drive = MotorDrive::kCurrent;
  T stall, no_load, coulomb;
  double smoothing = 0.05;
};

// The torques (u1, u2) the plant receives when the lagged commands (w1, w2)
// drive the wheels through the motors and the gearboxes (docs/model.md §13)
// at the wheels' speeds omega_L, omega_R: split into wheels, each limited by
// its motor and slowed by its friction, and summed again.
template <class T>
std::pair<T, T> DrivenTorques(const T& w1, const T& w2, const T& omega_L, const T& omega_R, const WheelDriveT<T>& d) {
  T left = T(0.5) * (w1 - w2), right = T(0.5) * (w1 + w2);
  if (d.motor) {
    const T slope = d.stall / d.no_load;
    const bool current = d.drive == MotorDrive::kCurrent;
    left = current ? CurrentDriveTorque(left, omega_L, d.stall, slope) : VoltageDriveTorque(left, omega_L, d.stall, slope);
    right = current ? CurrentDriveTorque(right, omega_R, d.stall, slope) : VoltageDriveTorque(right, omega_R, d.stall, slope);
  }
  const T smoothing(d.smoothing);
  left = left - CoulombFriction(omega_L, d.coulomb, smoothing);
  right = right - CoulombFriction(omega_R, d.coulomb, smoothing);
  return {left + right, right - left};
}

}  // namespace twbmr
