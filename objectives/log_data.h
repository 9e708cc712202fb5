// Logged data for identification (docs/model.md §8): the samples the residuals are
// formed from. io/log_csv.h reads and writes them.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct LogData {
  std::string file;
  std::vector<double> t, x, y, beta, alpha, v, alpha_dot, beta_dot, T_L, T_R;
  bool has_pose = false;  // x, y and beta were logged
  double Ts = 0;          // s, the sample period (checked uniform)

  int size() const { return static_cast<int>(t.size()); }
  double u1(int k) const { return T_L[k] + T_R[k]; }
  double u2(int k) const { return T_R[k] - T_L[k]; }
};

// The fewest samples worth identifying from.
inline constexpr int kMinLogSamples = 100;

}  // namespace twbmr
