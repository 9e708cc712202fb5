// Reference trajectories (docs/model.md §2).
#pragma once

#include <array>

#include <cmath>

namespace twbmr {

// What a reference gives the kinematic controller at time t.
struct ReferenceSample {
  double x_d = 0;         // m
  double y_d = 0;         // m
  double beta_d = 0;      // rad
  double V_d = 0;         // m/s
  double V_d_dot = 0;     // m/s^2
  double beta_dot_d = 0;  // rad/s
};

// A reference sample as a vector (the exported controller's reference[]),
// its entries by name, in this order.
enum ReferenceEntry : int { kRefXd = 0, kRefYd, kRefBetad, kRefVd, kRefVdDot, kRefBetaDotd, kReferenceSize };
inline constexpr const char* kReferenceNames[kReferenceSize] = {"x_d", "y_d", "beta_d", "V_d", "V_d_dot", "beta_dot_d"};
inline std::array<double, kReferenceSize> ReferenceVector(const ReferenceSample& r) {
  return {r.x_d, r.y_d, r.beta_d, r.V_d, r.V_d_dot, r.beta_dot_d};
}

// The wheels' torques as a vector (the exported controller's torque[]).
enum WheelEntry : int { kWheelL = 0, kWheelR, kNumWheels };
inline constexpr const char* kWheelTorqueNames[kNumWheels] = {"T_L", "T_R"};

enum class ReferenceType { kHold, kLine, kCircle };

// hold: a fixed pose (x0, y0, heading), V_d = 0 (the paper's balancing case).
// line: from (x0, y0) along heading at constant speed v (the paper's 1 m/s case).
// circle: from (x0, y0) with initial heading, at speed v on a circle of the
//   given radius, turning left (counter-clockwise) for radius > 0.
struct Reference {
  ReferenceType type = ReferenceType::kHold;
  double x0 = 0;       // m
  double y0 = 0;       // m
  double heading = 0;  // rad
  double v = 0;        // m/s (line, circle)
  double radius = 1;   // m (circle)

  ReferenceSample Evaluate(double t) const {
    ReferenceSample r;
    switch (type) {
      case ReferenceType::kHold:
        r.x_d = x0;
        r.y_d = y0;
        r.beta_d = heading;
        break;
      case ReferenceType::kLine:
        r.x_d = x0 + v * t * std::cos(heading);
        r.y_d = y0 + v * t * std::sin(heading);
        r.beta_d = heading;
        r.V_d = v;
        break;
      case ReferenceType::kCircle: {
        const double omega = v / radius;
        r.beta_d = heading + omega * t;
        r.x_d = x0 + radius * (std::sin(r.beta_d) - std::sin(heading));
        r.y_d = y0 - radius * (std::cos(r.beta_d) - std::cos(heading));
        r.V_d = v;
        r.beta_dot_d = omega;
        break;
      }
    }
    return r;
  }
};

}  // namespace twbmr
