// Human-readable tables of run metrics for the terminal.
#pragma once

#include <string>
#include <vector>

#include "objectives/metrics.h"

namespace twbmr {

// One column per run, one row per metric.
std::string FormatMetricsTable(const std::vector<std::string>& titles, const std::vector<RunMetrics>& runs);

}  // namespace twbmr
