// Physical parameters of the two-wheeled balancing robot (docs/model.md §1, paper §4).
#pragma once

#include <string_view>

namespace twbmr {

// Parameters of the Lagrangian model, templated on the scalar so that the same
// struct carries ceres::Jet values during identification. Defaults are the
// paper's robot.
template <typename T>
struct PlantParamsT {
  T D = T(0.6);      // m, distance between the two wheels
  T L = T(0.5);      // m, axle to the pendulum's centre of mass
  T R = T(0.15);     // m, wheel radius
  T m_p = T(27.0);   // kg, pendulum (body) mass, wheels excluded
  T m_w = T(2.0);    // kg, mass of one wheel
  T J = T(0.0225);   // kg m^2, wheel inertia about its axle
  T K = T(0.015);    // kg m^2, wheel inertia about a diameter
  T I_A = T(0.005);  // kg m^2, body inertia about b1 (roll)
  T I_B = T(0.005);  // kg m^2, body inertia about b2 (pitch)
  T I_C = T(0.002);  // kg m^2, body inertia about b3 (yaw)
  T g = T(9.81);     // m/s^2, gravity
  T c = T(0.7);      // N m s/rad, viscous coefficient of the wheel-body bearing

  // The same parameters in another scalar type (e.g. double -> ceres::Jet).
  template <typename U>
  PlantParamsT<U> cast() const {
    PlantParamsT<U> out;
    out.D = U(D);
    out.L = U(L);
    out.R = U(R);
    out.m_p = U(m_p);
    out.m_w = U(m_w);
    out.J = U(J);
    out.K = U(K);
    out.I_A = U(I_A);
    out.I_B = U(I_B);
    out.I_C = U(I_C);
    out.g = U(g);
    out.c = U(c);
    return out;
  }
};

using PlantParams = PlantParamsT<double>;

// YAML names of the parameters, in a fixed order (identification, reports).
inline constexpr const char* kPlantParamNames[] = {"D",   "L",   "R",   "m_p", "m_w", "J",
                                                   "K",   "I_A", "I_B", "I_C", "g",   "c"};
inline constexpr int kNumPlantParams = 12;

// The member at index i of kPlantParamNames (0 <= i < kNumPlantParams).
template <typename T>
T& PlantParamAt(PlantParamsT<T>& p, int i) {
  T* const fields[] = {&p.D, &p.L, &p.R, &p.m_p, &p.m_w, &p.J, &p.K, &p.I_A, &p.I_B, &p.I_C, &p.g, &p.c};
  return *fields[i];
}
template <typename T>
const T& PlantParamAt(const PlantParamsT<T>& p, int i) {
  return PlantParamAt(const_cast<PlantParamsT<T>&>(p), i);
}

// Index of the named parameter in kPlantParamNames, or -1.
inline int PlantParamIndex(const std::string_view name) {
  for (int i = 0; i < kNumPlantParams; ++i) {
    if (name == kPlantParamNames[i]) return i;
  }
  return -1;
}

// Pointer to the named member, or nullptr for an unknown name.
template <typename T>
T* PlantParamByName(PlantParamsT<T>& p, const std::string_view name) {
  const int i = PlantParamIndex(name);
  return i < 0 ? nullptr : &PlantParamAt(p, i);
}

}  // namespace twbmr
