#include "report/metrics_table.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

namespace twbmr {
namespace {

// The cells, header row first: what both styles draw.
std::vector<std::vector<std::string>> Cells(const std::vector<std::string>& titles, const std::vector<RunMetrics>& runs) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"metric", "unit"});
  rows.back().insert(rows.back().end(), titles.begin(), titles.end());
  rows.push_back({"outcome", ""});
  for (const RunMetrics& m : runs) rows.back().push_back(OutcomeName(m.outcome));
  for (const std::string& name : MetricNames()) {
    rows.push_back({name, MetricUnit(name)});
    for (const RunMetrics& m : runs) {
      const double v = ReportedMetric(m, name);
      rows.back().push_back(std::isinf(v) ? "never" : fmt::format("{:.6g}", v));
    }
  }
  return rows;
}

std::string Terminal(const std::vector<std::vector<std::string>>& rows) {
  std::size_t width = 14;
  for (std::size_t i = 2; i < rows.front().size(); ++i) width = std::max(width, rows.front()[i].size() + 2);
  fmt::memory_buffer out;
  for (const auto& row : rows) {
    fmt::format_to(std::back_inserter(out), "{:<18}{:<11}", row[0], row[1]);
    for (std::size_t i = 2; i < row.size(); ++i) fmt::format_to(std::back_inserter(out), "{:>{}}", row[i], width);
    fmt::format_to(std::back_inserter(out), "\n");
  }
  return fmt::to_string(out);
}

std::string Markdown(const std::vector<std::vector<std::string>>& rows) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    fmt::format_to(o, "| {} |\n", fmt::join(rows[r], " | "));
    if (r == 0) fmt::format_to(o, "|---|---|{}\n", fmt::join(std::vector<std::string>(rows[r].size() - 2, "---:|"), ""));
  }
  return fmt::to_string(out);
}

}  // namespace

std::string FormatMetricsTable(const std::vector<std::string>& titles, const std::vector<RunMetrics>& runs,
                               TableStyle style) {
  const auto rows = Cells(titles, runs);
  return style == TableStyle::kMarkdown ? Markdown(rows) : Terminal(rows);
}

}  // namespace twbmr
