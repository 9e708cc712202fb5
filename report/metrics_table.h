// The one table of run metrics: a row per metric, a column per run, drawn
// for the terminal (simulate, tune) or as Markdown (reports).
#pragma once

#include <string>
#include <vector>

#include "objectives/metrics.h"

namespace twbmr {

enum class TableStyle { kTerminal, kMarkdown };

// titles: one per run. The outcome row comes first, then every metric of
// MetricNames().
std::string FormatMetricsTable(const std::vector<std::string>& titles, const std::vector<RunMetrics>& runs,
                               TableStyle style = TableStyle::kTerminal);

}  // namespace twbmr
