// The CSV of a run (docs/model.md §8).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/simulator.h"

namespace twbmr {

// T_L and T_R are the commanded wheel torques; wheel_L and wheel_R what the
// wheels get at the sample, through the lag, the motor and the friction.
inline constexpr int kRunCsvColumns = 20;
inline constexpr const char* kRunCsvNames[kRunCsvColumns] = {
    "t",  "x",  "y",   "beta", "alpha", "v",   "alpha_dot", "beta_dot", "u1",     "u2",
    "T_L", "T_R", "e_x", "e_y", "e_beta", "x_d", "y_d",       "beta_d",   "wheel_L", "wheel_R"};

// The position of the column of that name in kRunCsvNames, -1 for none.
inline int RunCsvColumn(std::string_view name) {
  for (int i = 0; i < kRunCsvColumns; ++i) {
    if (name == kRunCsvNames[i]) return i;
  }
  return -1;
}

// One row's values, in the order of kRunCsvNames.
std::array<double, kRunCsvColumns> RunCsvRow(const Sample& r);

// The header line and one row's line of the CSV, numbers printed
// shortest-round-trip (exact).
std::string RunCsvHeader();
void AppendRunCsvLine(const Sample& r, std::string* out);

// The rows as CSV text.
std::string FormatRunCsv(const std::vector<Sample>& rows);

}  // namespace twbmr
