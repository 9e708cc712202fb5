// Logged data for identification (docs/model.md §8): the samples the residuals are
// formed from, in SI units, with the log's own sample times. io/log_csv.h
// reads and writes them.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace twbmr {

struct LogData {
  std::string file;
  std::vector<double> t, x, y, beta, alpha, v, alpha_dot, beta_dot, T_L, T_R;
  bool has_pose = false;  // x, y and beta were logged
  double Ts = 0;          // s, the median sample period
  double period_min = 0, period_max = 0;  // s, the shortest and longest period within a segment
  // Rows [first, last) that run without a gap; a period longer than the
  // layout's max_gap median periods ends one segment and starts the next.
  std::vector<std::pair<int, int>> segments;
  std::vector<std::string> columns;  // "alpha <- pitch_deg x 0.0174533", one per signal read

  int size() const { return static_cast<int>(t.size()); }
  double u1(int k) const { return T_L[k] + T_R[k]; }
  double u2(int k) const { return T_R[k] - T_L[k]; }
  // The period row k held its torques: t[k+1] - t[k].
  double h(int k) const { return t[k + 1] - t[k]; }
};

// Sets Ts to the median sample period, and the segments: a period longer
// than max_gap median periods ends one and starts the next.
void FindSegments(LogData* log, double max_gap);

// The fewest samples worth identifying from.
inline constexpr int kMinLogSamples = 100;

}  // namespace twbmr
