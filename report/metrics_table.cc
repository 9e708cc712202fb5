#include "report/metrics_table.h"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

namespace twbmr {

std::string FormatMetricsTable(const std::vector<std::string>& titles, const std::vector<RunMetrics>& runs) {
  fmt::memory_buffer out;
  auto line = std::back_inserter(out);
  std::size_t width = 14;
  for (const std::string& t : titles) width = std::max(width, t.size() + 2);
  fmt::format_to(line, "{:<18}", "metric");
  for (const std::string& t : titles) fmt::format_to(line, "{:>{}}", t, width);
  fmt::format_to(line, "\n{:<18}", "outcome");
  for (const RunMetrics& m : runs) fmt::format_to(line, "{:>{}}", OutcomeName(m.outcome), width);
  fmt::format_to(line, "\n");
  for (const std::string& name : MetricNames()) {
    fmt::format_to(line, "{:<18}", name);
    for (const RunMetrics& m : runs) fmt::format_to(line, "{:>{}.6g}", MetricByName(m, name), width);
    fmt::format_to(line, "\n");
  }
  return fmt::to_string(out);
}

}  // namespace twbmr
