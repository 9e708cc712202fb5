// Regression records of cost values (`twbmr check FILE`): each names a job, a
// gain set, a cost over scenarios, the recorded cost and key metrics, and a
// tolerance |now - recorded| <= abs + rel |recorded|.
#pragma once

#include <string>
#include <cmath>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "objectives/cost.h"
#include "job/job.h"

namespace twbmr {

struct Tolerance {
  double rel = 1e-9;
  double abs = 1e-12;
  bool Holds(double recorded, double now) const { return std::abs(now - recorded) <= abs + rel * std::abs(recorded); }
};

struct RegressionRecord {
  std::string name;
  std::string job;    // as written in the file (relative to it)
  std::string gains;  // gain file as written; empty: the job's gains
  YAML::Node cost_yaml;  // kept to write the record back unchanged
  CostSpec cost;
  Job loaded_job;
  Gains loaded_gains;
  double recorded_cost = 0;
  std::vector<std::pair<std::string, double>> recorded_metrics;  // "scenario.metric" -> value
  Tolerance tolerance;
  // false: the record has no `recorded:` yet; check fails it, --update
  // records the cost and kDefaultMetrics of each scenario.
  bool recorded = true;
};

// What a new record keeps of each of its scenarios.
inline const char* const kDefaultMetrics[] = {"settle_all", "overshoot_alpha", "peak_torque"};

struct RegressionFile {
  std::string path;
  std::vector<RegressionRecord> records;
};

RegressionFile LoadRegressionFile(const std::string& path);

struct CheckRow {
  std::string record, quantity;
  double recorded = 0, now = 0;
  Tolerance tolerance;
  bool never_recorded = false;
  bool ok() const { return !never_recorded && tolerance.Holds(recorded, now); }
};

// Recomputes every record; one row per recorded quantity.
std::vector<CheckRow> RunChecks(const RegressionFile& file);

// The file's text with every recorded value replaced by its value now.
std::string FormatRegressionFile(const RegressionFile& file, const std::vector<CheckRow>& rows);

// A record of the job (and gain file, empty: the job's gains) as the
// regression file at file_path names them, over every scenario of the job
// with the cost {settle_all: 1, overshoot_alpha: 1, itae_alpha: 1}; not
// recorded yet.
RegressionRecord NewRecord(const std::string& name, const std::string& job_path, const std::string& gains_path,
                           const std::string& file_path);

// Rows that keep every record's recorded values as they are (for writing a
// file back with a record added).
std::vector<CheckRow> RecordedRows(const RegressionFile& file);

}  // namespace twbmr
