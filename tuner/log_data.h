// Logged data for identification (SPEC §8): a CSV with a header and at least
// t, v, alpha, alpha_dot, beta_dot, T_L, T_R; x, y, beta where present.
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

// Reads and validates a log: every required column present, every value a
// finite number, time strictly increasing with the period Ts (to 1 %), at
// least kMinLogSamples rows. Errors are InputErrors naming file, line and
// column.
LogData ReadLog(const std::string& path, double Ts);

// CSV text of a log (the columns ReadLog reads, plus u1 and u2).
std::string FormatLogCsv(const LogData& log);

}  // namespace twbmr
