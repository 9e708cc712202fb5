#include "report/on_robot.h"

#include <array>
#include <filesystem>
#include <iterator>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "io/csv_columns.h"

namespace twbmr {
namespace {

// One scenario's row of a robustness summary.csv.
struct RobotRow {
  std::string scenario;
  double samples, falls, settle_p5, settle_p50, settle_p95, peak_p50, late_p50, late_max, saturation_p95, u2_late_max;
};

std::vector<RobotRow> ReadRobotSummary(const std::string& path) {
  const std::array<const char*, 11> columns = {"scenario",        "samples",         "falls",
                                               "settle_all_p5",   "settle_all_p50",  "settle_all_p95",
                                               "peak_torque_p50", "chatter_u1_late_p50", "chatter_u1_late_max",
                                               "saturation_p95",  "chatter_u2_late_max"};
  std::vector<RobotRow> rows;
  for (const CsvRow<11>& r : ReadCsvColumns(path, columns)) {
    double v[10];
    for (int i = 1; i < 11; ++i) v[i - 1] = CsvNumber(r.cells[i], path, r.line, columns[i]);
    rows.push_back({r.cells[0], v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]});
  }
  return rows;
}

}  // namespace

// Gain sets on one robot's Monte-Carlo (`twbmr robustness` of each, left in
// on_robot/ beside the report by scripts/main.sh): this set, the robot's
// set tuned for an ideal actuator, and the robot's set tuned with its motor.
std::string OnARobot(const std::string& dir) {
  const std::pair<const char*, const char*> sets[] = {
      {"paper", "paper_set"}, {"robot, ideal actuator", "ideal_actuator_set"}, {"robot, with its motor", "robot_set"}};
  std::vector<std::pair<std::string, std::string>> found;
  for (const auto& [name, folder] : sets) {
    const std::string file = dir + "/on_robot/" + folder + "/summary.csv";
    if (std::filesystem::exists(file)) found.emplace_back(name, file);
  }
  if (found.size() < 2) return "";
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## On a robot\n\nThis set and the sets tuned for the robot of `configs/robot.yaml` "
                    "(`on_robot/` holds one folder a set), each run on the same fresh plant samples of that robot's "
                    "uncertainty, with its sensors, delay, alpha bias, torque limit and motor lag, where it has one "
                    "(`twbmr robustness`, `on_robot/*/samples.csv`). Quantiles are over the samples that "
                    "stayed up; the torque rates are u1's and u2's over each run's second half (`chatter_u1_late`, "
                    "`chatter_u2_late`), saturation "
                    "the fraction of samples at the torque limit.\n\n"
                    "| scenario | set | falls | settle_all 5 / 50 / 95 % (s) | peak torque, median (N m) | "
                    "u1's steady torque rate, median / max (N m/s) | u2's, max (N m/s) | saturation, 95 % |\n"
                    "|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, file] : found) {
    for (const RobotRow& r : ReadRobotSummary(file)) {
      fmt::format_to(o, "| {} | {} | {}/{} | {:.3f} / {:.3f} / {:.3f} | {:.1f} | {:.4g} / {:.4g} | {:.4g} | {:.3g} |\n",
                     r.scenario, name, r.falls, r.samples, r.settle_p5, r.settle_p50, r.settle_p95, r.peak_p50, r.late_p50,
                     r.late_max, r.u2_late_max, r.saturation_p95);
    }
  }
  fmt::format_to(o, "\nThe robot's reports: `on_robot/*/report.md`.\n\n");
  return fmt::to_string(out);
}

}  // namespace twbmr
