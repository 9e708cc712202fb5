#include "io/compare_file.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "io/yaml_reader.h"
#include "io/yaml_writer.h"

namespace twbmr {

std::string FormatCompareStudy(const CompareStudy& s) {
  YAML::Emitter out;
  out << YAML::Comment("Controllers compared by twbmr compare: each tuned through the job's stages, cost and budget "
                       "from the same seeds.");
  out << YAML::BeginMap;
  out << YAML::Key << "job" << YAML::Value << YAML::DoubleQuoted << s.job;
  out << YAML::Key << "controllers" << YAML::Value << YAML::Flow << s.controllers;
  out << YAML::Key << "seeds" << YAML::Value << YAML::Flow << s.seed_list;
  out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  for (const CompareStudy::Row& row : s.rows) {
    out << YAML::Key << row.metric << YAML::Value << YAML::BeginMap;
    for (const CompareStudy::Cell& c : row.cells) {
      out << YAML::Key << c.controller << YAML::Value << YAML::Flow << YAML::BeginMap;
      EmitKeyFloat(out, "median", c.median);
      EmitKeyFloat(out, "low_95", c.low);
      EmitKeyFloat(out, "high_95", c.high);
      out << YAML::EndMap;
    }
    EmitKeyFloat(out, "mann_whitney_u", row.u);
    EmitKeyFloat(out, "p", row.p);
    out << YAML::Key << "exact" << YAML::Value << row.exact;
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {

// A number, where a settling that never came is .inf.
double ValueOrNever(MapReader& r, const std::string& key) {
  if (!r.Has(key)) r.FailMissing(key);
  try {
    const double v = r.Node(key).as<double>();
    if (std::isnan(v)) r.Fail(key, "expected a number or .inf, got .nan");
    return v;
  } catch (const YAML::Exception&) {
    r.Fail(key, "expected a number or .inf");
  }
}

}  // namespace

CompareStudy ReadCompareStudy(const std::string& path) {
  MapReader root(LoadYamlFile(path), "", path);
  CompareStudy s;
  root.Read("job", &s.job);
  s.controllers = ReadNameList(root, "controllers");
  const YAML::Node seeds = root.Node("seeds");
  if (!seeds.IsSequence()) root.Fail("seeds", "expected the list of seeds");
  for (const YAML::Node& n : seeds) s.seed_list.push_back(n.as<unsigned long long>());
  s.seeds = static_cast<int>(s.seed_list.size());
  MapReader metrics = root.Map("metrics");
  for (const std::string& name : metrics.Keys()) {
    MapReader m = metrics.Map(name);
    CompareStudy::Row row;
    row.metric = name;
    for (const std::string& c : s.controllers) {
      MapReader cell = m.Map(c);
      CompareStudy::Cell out{c};
      out.median = ValueOrNever(cell, "median");
      out.low = ValueOrNever(cell, "low_95");
      out.high = ValueOrNever(cell, "high_95");
      cell.Finish();
      row.cells.push_back(out);
    }
    if (!m.Read("p", &row.p)) m.FailMissing("p");
    m.Read("mann_whitney_u", &row.u);
    m.Read("exact", &row.exact);
    m.Finish();
    s.rows.push_back(row);
  }
  metrics.Finish();
  root.Finish();
  return s;
}

}  // namespace twbmr
