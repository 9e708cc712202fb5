// The CSV file of a log (docs/model.md §8): a header and one row per
// sample. twbmr's own layout names its columns t, v, alpha, alpha_dot,
// beta_dot, T_L, T_R (x, y, beta where present) in SI units; a robot's log
// is read through a LogLayout that names its columns and scales them.
#pragma once

#include <string>

#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

// Reads and validates a log: every signal of the layout in a column of the
// header (once), every value a finite number, time strictly increasing, at
// least kMinLogSamples rows. The sample times are the log's own: jitter is
// kept, and a period longer than layout.max_gap median periods splits the
// log into segments. Errors are InputErrors naming file, line and column,
// and for a column the layout names, the job's key.
LogData ReadLog(const std::string& path, const LogLayout& layout = LogLayout::Default());

// One line about a log: rows, sample period (median, min, max), the columns
// read and the segments.
std::string LogSummary(const LogData& log);

// CSV text of a log. In the default layout: the columns ReadLog reads, plus
// u1 and u2. In another: each signal the layout names, under its column's
// name and in its units (number = (value - offset) / scale).
std::string FormatLogCsv(const LogData& log, const LogLayout& layout = LogLayout::Default());

}  // namespace twbmr
