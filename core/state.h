// The robot's state vector (docs/model.md §1).
#pragma once

#include <Eigen/Core>

namespace twbmr {

// s = (x, y, beta, alpha, v, alpha_dot, beta_dot): axle midpoint position (m),
// heading (rad), tilt (rad, 0 upright, positive leaning forward), forward speed
// (m/s), pitch rate and yaw rate (rad/s).
template <typename T>
using StateT = Eigen::Matrix<T, 7, 1>;
using State = StateT<double>;

enum StateIndex : int { kX = 0, kY, kBeta, kAlpha, kV, kAlphaDot, kBetaDot, kStateSize };

inline constexpr const char* kStateNames[kStateSize] = {"x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot"};

}  // namespace twbmr
