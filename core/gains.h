// The 13 design gains of the hybrid controller (paper Table 1, docs/model.md §3).
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace twbmr {

inline constexpr int kNumGains = 13;
inline constexpr const char* kGainNames[kNumGains] = {"kx", "kbeta", "c1", "c2", "c3", "c4", "c5",
                                                      "k1", "k2",    "k3", "k4", "gamma", "zeta"};

struct Gains {
  double kx = 0;     // 1/s, backstepping gain on e_x (eq. 40)
  double kbeta = 0;  // 1/s, backstepping gain on the heading error (eq. 40)
  double c1 = 0;     // 1/s, linear term of S_x (eq. 45)
  double c2 = 0;     // terminal term of S_x (eq. 45)
  double c3 = 0;     // 1/s, linear term of S_alpha (eq. 45)
  double c4 = 0;     // terminal term of S_alpha (eq. 45)
  double c5 = 0;     // 1/s, slope of S_beta (eq. 52)
  double k1 = 0;     // switching gain on S (eq. 47)
  double k2 = 0;     // 1/s, proportional reaching gain on S (eq. 47)
  double k3 = 0;     // switching gain on S_beta (eq. 56)
  double k4 = 0;     // 1/s, proportional reaching gain on S_beta (eq. 56)
  double gamma = 0;  // weight of S_x in S = zeta S_alpha + gamma S_x (eq. 46)
  double zeta = 0;   // weight of S_alpha (eq. 46)

  // Whether every gain is a finite number >= 0; when not, the first one that
  // is not and what is wrong (every reader of gains checks them with this).
  bool IsValid(std::string* key, std::string* error) const;

  std::array<double, kNumGains> ToArray() const {
    return {kx, kbeta, c1, c2, c3, c4, c5, k1, k2, k3, k4, gamma, zeta};
  }
  static Gains FromArray(const std::array<double, kNumGains>& a) {
    return {a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12]};
  }
};

// Index of a gain by its YAML name, or -1.
inline int GainIndex(std::string_view name) {
  for (int i = 0; i < kNumGains; ++i) {
    if (name == kGainNames[i]) return i;
  }
  return -1;
}

}  // namespace twbmr
