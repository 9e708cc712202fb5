// The CSV file of a log (docs/model.md §8): a header and at least t, v, alpha,
// alpha_dot, beta_dot, T_L, T_R; x, y, beta where present.
#pragma once

#include <string>

#include "objectives/log_data.h"

namespace twbmr {

// Reads and validates a log: every required column present, every value a
// finite number, time strictly increasing with the period Ts (to 1 %), at
// least kMinLogSamples rows. Errors are InputErrors naming file, line and
// column.
LogData ReadLog(const std::string& path, double Ts);

// CSV text of a log (the columns ReadLog reads, plus u1 and u2).
std::string FormatLogCsv(const LogData& log);

}  // namespace twbmr
