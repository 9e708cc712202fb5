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
#include "io/job.h"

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
};

struct RegressionFile {
  std::string path;
  std::vector<RegressionRecord> records;
};

RegressionFile LoadRegressionFile(const std::string& path);

struct CheckRow {
  std::string record, quantity;
  double recorded = 0, now = 0;
  Tolerance tolerance;
  bool ok() const { return tolerance.Holds(recorded, now); }
};

// Recomputes every record; one row per recorded quantity.
std::vector<CheckRow> RunChecks(const RegressionFile& file);

// The file's text with every recorded value replaced by its value now.
std::string FormatRegressionFile(const RegressionFile& file, const std::vector<CheckRow>& rows);

}  // namespace twbmr
