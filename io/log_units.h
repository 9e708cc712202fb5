// Units checked before a fit: a rate column must be the derivative of its
// angle's column, and a balancing robot's pitch stays below 90 degrees. A
// log with one column in degrees and read as radians fails here, in
// seconds, naming the column and the scale it needs, instead of fitting for
// minutes to a wrong answer.
#pragma once

#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

// The least-squares slope of an angle's increments over short windows
// against its rate's integral over the same windows: 1 for consistent
// units, 180/pi when the angle is in degrees and the rate in radians, pi/180
// the other way round. NaN when the angle barely moves.
double RateSlope(const LogData& log, const std::vector<double>& angle, const std::vector<double>& rate, bool wraps);

// Throws an InputError naming the log, its header line, the column and the
// job's key, with the scale the column needs, when the pitch reaches 90
// degrees or a rate disagrees with its angle (alpha_dot with alpha, and
// beta_dot with beta where the layout reads the yaw; without the yaw, a yaw
// rate over a turn a second).
void CheckLogUnits(const LogData& log, const LogLayout& layout);

}  // namespace twbmr
