#include "verify/regression.h"

#include <filesystem>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "base/input_error.h"
#include "objectives/objective.h"
#include "io/job_reader.h"
#include "io/yaml_writer.h"

namespace twbmr {
namespace {

std::string RelativeTo(const std::string& file, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / path).string();
}

void ReadRecorded(MapReader rr, RegressionRecord* out);

RegressionRecord ReadRecord(MapReader r, const std::string& file) {
  RegressionRecord rec;
  if (!r.Read("name", &rec.name)) r.FailMissing("name");
  if (!r.Read("job", &rec.job)) r.FailMissing("job");
  r.Read("gains", &rec.gains);
  rec.loaded_job = LoadJob(RelativeTo(file, rec.job));
  if (!rec.gains.empty()) {
    rec.loaded_gains = LoadGainsFile(RelativeTo(file, rec.gains), &rec.loaded_job);
  } else if (rec.loaded_job.gains) {
    rec.loaded_gains = *rec.loaded_job.gains;
  } else {
    r.Fail("gains", "the job has no gains: name a gain file");
  }
  if (!r.Has("cost")) r.FailMissing("cost");
  rec.cost_yaml = r.node()["cost"];
  rec.cost = ReadCost(r.Map("cost"), rec.loaded_job);
  rec.recorded = r.Has("recorded");
  if (!rec.recorded) {
    for (const std::string& sc : rec.cost.scenarios) {
      for (const char* m : kDefaultMetrics) rec.recorded_metrics.emplace_back(sc + "." + m, 0.0);
    }
  }
  if (rec.recorded) ReadRecorded(r.Map("recorded"), &rec);
  if (r.Has("tolerance")) {
    MapReader t = r.Map("tolerance");
    if (t.Read("rel", &rec.tolerance.rel)) RequireNonNegative(t, "rel", rec.tolerance.rel);
    if (t.Read("abs", &rec.tolerance.abs)) RequireNonNegative(t, "abs", rec.tolerance.abs);
    t.Finish();
  }
  r.Finish();
  return rec;
}

void ReadRecorded(MapReader rr, RegressionRecord* out) {
  RegressionRecord& rec = *out;
  if (!rr.Read("cost", &rec.recorded_cost)) rr.FailMissing("cost");
  if (rr.Has("metrics")) {
    MapReader m = rr.Map("metrics");
    for (const std::string& key : m.Keys()) {
      const auto dot = key.find('.');
      if (dot == std::string::npos || !IsMetricName(key.substr(dot + 1))) {
        m.Fail(key, "expected scenario.metric, e.g. balance.settle_all");
      }
      const std::string scenario = key.substr(0, dot);
      if (std::find(rec.cost.scenarios.begin(), rec.cost.scenarios.end(), scenario) == rec.cost.scenarios.end()) {
        m.Fail(key, "scenario '" + scenario + "' is not among the cost's scenarios");
      }
      double v = 0;
      m.Read(key, &v);
      rec.recorded_metrics.emplace_back(key, v);
    }
    m.Finish();
  }
  rr.Finish();
}


}  // namespace

RegressionFile LoadRegressionFile(const std::string& path) {
  RegressionFile f;
  f.path = path;
  MapReader root(LoadYamlFile(path), "", path);
  if (!root.Has("records")) root.FailMissing("records");
  const YAML::Node list = root.Node("records");
  if (!list.IsSequence() || list.size() == 0) root.Fail("records", "expected a non-empty list, got " + Describe(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    f.records.push_back(ReadRecord(MapReader(list[i], fmt::format("records[{}]", i), path), path));
  }
  root.Finish();
  return f;
}

std::vector<CheckRow> RunChecks(const RegressionFile& file) {
  std::vector<CheckRow> rows;
  for (const RegressionRecord& rec : file.records) {
    const Objective objective(rec.loaded_job.plant, rec.cost, ResolveScenarios(rec.loaded_job, rec.cost));
    const Evaluation ev = objective.Evaluate(rec.loaded_gains);
    rows.push_back({rec.name, "cost", rec.recorded_cost, ev.cost, rec.tolerance, !rec.recorded});
    for (const auto& [key, recorded] : rec.recorded_metrics) {
      const auto dot = key.find('.');
      const auto at = std::find(rec.cost.scenarios.begin(), rec.cost.scenarios.end(), key.substr(0, dot));
      const RunMetrics& m = ev.metrics[static_cast<std::size_t>(at - rec.cost.scenarios.begin())];
      rows.push_back({rec.name, key, recorded, MetricByName(m, key.substr(dot + 1)), rec.tolerance, !rec.recorded});
    }
  }
  return rows;
}

std::string FormatRegressionFile(const RegressionFile& file, const std::vector<CheckRow>& rows) {
  std::map<std::pair<std::string, std::string>, double> now;
  for (const CheckRow& r : rows) now[{r.record, r.quantity}] = r.now;
  YAML::Emitter out;
  out << YAML::Comment("Regression records for `twbmr check`; rewritten by `twbmr check --update`.");
  out << YAML::BeginMap << YAML::Key << "records" << YAML::Value << YAML::BeginSeq;
  for (const RegressionRecord& rec : file.records) {
    // Block said each time: after a Node emitted in flow, yaml-cpp 0.7 keeps
    // flow for the groups that follow.
    out << YAML::Block << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << rec.name;
    out << YAML::Key << "job" << YAML::Value << rec.job;
    if (!rec.gains.empty()) out << YAML::Key << "gains" << YAML::Value << rec.gains;
    out << YAML::Key << "cost" << YAML::Value << YAML::Flow << rec.cost_yaml;
    out << YAML::Key << "recorded" << YAML::Value << YAML::Block << YAML::BeginMap;
    EmitKeyFloat(out, "cost", now.at({rec.name, "cost"}));
    if (!rec.recorded_metrics.empty()) {
      out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
      for (const auto& [key, v] : rec.recorded_metrics) EmitKeyFloat(out, key.c_str(), now.at({rec.name, key}));
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
    out << YAML::Key << "tolerance" << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitKeyFloat(out, "rel", rec.tolerance.rel);
    EmitKeyFloat(out, "abs", rec.tolerance.abs);
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

RegressionRecord NewRecord(const std::string& name, const std::string& job_path, const std::string& gains_path,
                           const std::string& file_path) {
  namespace fs = std::filesystem;
  const fs::path base = fs::absolute(file_path).parent_path();
  RegressionRecord rec;
  rec.name = name;
  rec.job = fs::absolute(job_path).lexically_normal().lexically_relative(base).string();
  rec.gains = gains_path.empty() ? "" : fs::absolute(gains_path).lexically_normal().lexically_relative(base).string();
  rec.loaded_job = LoadJob(job_path);
  if (!gains_path.empty()) {
    rec.loaded_gains = LoadGainsFile(gains_path, &rec.loaded_job);
  } else if (rec.loaded_job.gains) {
    rec.loaded_gains = *rec.loaded_job.gains;
  } else {
    throw InputError(job_path + ": gains: missing; name a gain file with --gains");
  }
  YAML::Node cost;
  for (const Scenario& sc : rec.loaded_job.scenarios) cost["scenarios"].push_back(sc.name);
  cost["terms"]["settle_all"] = 1;
  cost["terms"]["overshoot_alpha"] = 1;
  cost["terms"]["itae_alpha"] = 1;
  rec.cost_yaml = cost;
  // Read as a file would give it back, so that check finds what init wrote.
  rec.cost = ReadCost(MapReader(cost, "cost", file_path), rec.loaded_job);
  rec.recorded = false;
  for (const std::string& sc : rec.cost.scenarios) {
    for (const char* m : kDefaultMetrics) rec.recorded_metrics.emplace_back(sc + "." + m, 0.0);
  }
  return rec;
}

std::vector<CheckRow> RecordedRows(const RegressionFile& file) {
  std::vector<CheckRow> rows;
  for (const RegressionRecord& rec : file.records) {
    rows.push_back({rec.name, "cost", rec.recorded_cost, rec.recorded_cost, rec.tolerance});
    for (const auto& [key, v] : rec.recorded_metrics) rows.push_back({rec.name, key, v, v, rec.tolerance});
  }
  return rows;
}

}  // namespace twbmr
