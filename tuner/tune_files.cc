#include "tuner/tune_files.h"

#include <iterator>
#include <limits>

#include <fmt/format.h>
#include <nlopt.hpp>
#include <yaml-cpp/yaml.h>

#include "io/gain_file.h"
#include "io/identification_file.h"
#include "io/plant_file.h"
#include "io/yaml_writer.h"

namespace twbmr {
namespace {

void EmitStages(YAML::Emitter& out, const std::vector<StageResult>& stages) {
  out << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
  for (const StageResult& s : stages) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name;
    EmitKeyFloat(out, "cost", s.cost);
    out << YAML::Key << "evaluations" << YAML::Value << s.evaluations;
    out << YAML::Key << "best_start" << YAML::Value << s.best_start;
    // The starts' spread: how far the search's answer depends on its start.
    if (!s.starts.empty()) {
      out << YAML::Key << "starts" << YAML::Value << static_cast<int>(s.starts.size());
      EmitKeyFloat(out, "starts_best", s.SpreadBest());
      EmitKeyFloat(out, "starts_median", s.SpreadMedian());
      EmitKeyFloat(out, "starts_worst", s.SpreadWorst());
    }
    out << YAML::Key << "termination" << YAML::Value << YAML::Flow << s.terminations << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void EmitMetrics(YAML::Emitter& out, const Job& job, const std::vector<RunMetrics>& metrics) {
  out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    out << YAML::Key << job.scenarios[i].name << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "outcome" << YAML::Value << OutcomeName(metrics[i].outcome);
    for (const std::string& name : MetricNames()) EmitKeyFloat(out, name.c_str(), ReportedMetric(metrics[i], name));
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string FormatGainsYaml(const TuneResult& r, const Provenance& p, const Job& job,
                            const std::vector<RunMetrics>& metrics) {
  YAML::Emitter out;
  out << YAML::Comment(fmt::format("Gain set tuned by twbmr tune{}.", r.interrupted ? " (INTERRUPTED: best so far)" : ""));
  out << YAML::BeginMap;
  out << YAML::Key << "gains" << YAML::Value;
  EmitGains(out, r.best);
  // The options the set was tuned with: a gain file carries them (commands
  // that read it apply them), since a set tuned with a boundary layer is not
  // the same controller without one.
  // An HSMC set says so: commands that read it run HSMC where its job runs FTSMC.
  out << YAML::Key << "controller" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (job.controller.type == ControllerType::kHsmc) out << YAML::Key << "type" << YAML::Value << "hsmc";
  EmitKeyFloat(out, "boundary_layer", r.best_set.boundary_layer);
  EmitKeyFloat(out, "eps", r.best_set.eps);
  EmitLowpass(out, r.best_set.lowpass);
  out << YAML::EndMap;
  // The nominal model the set was tuned on (the controller's own model,
  // e.g. an identified plant): what a deployed controller is built with.
  out << YAML::Key << "plant" << YAML::Value;
  EmitPlant(out, job.plant);
  // The robot it was tuned for, where an identification said (tune
  // --identified): the commands that read the set use it again.
  if (job.identified_robot) {
    out << YAML::Key << "tuned_for" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "identified" << YAML::Value << YAML::DoubleQuoted << job.identified_file;
    out << YAML::Key << "identified_hash" << YAML::Value << job.identified_hash;
    EmitIdentifiedRobot(out, *job.identified_robot);
    out << YAML::EndMap;
  }
  out << YAML::Key << "start_gains" << YAML::Value;
  EmitGains(out, r.start);
  EmitKeyFloat(out, "cost", r.final_cost);
  out << YAML::Key << "interrupted" << YAML::Value << r.interrupted;
  out << YAML::Key << "evaluations" << YAML::Value << r.evaluations;
  out << YAML::Key << "seed" << YAML::Value << p.seed;
  out << YAML::Key << "job" << YAML::Value << YAML::DoubleQuoted << p.job_file;
  out << YAML::Key << "job_hash" << YAML::Value << p.job_hash;
  out << YAML::Key << "versions" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "twbmr" << YAML::Value << YAML::DoubleQuoted << TWBMR_VERSION;
  out << YAML::Key << "nlopt" << YAML::Value << YAML::DoubleQuoted
      << fmt::format("{}.{}.{}", nlopt::version_major(), nlopt::version_minor(), nlopt::version_bugfix());
  out << YAML::EndMap;
  EmitStages(out, r.stages);
  EmitMetrics(out, job, metrics);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string FormatStartsCsv(const TuneResult& r) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "stage,start,rounds,evaluations,best_cost,is_best\n");
  for (const StageResult& s : r.stages) {
    for (const StartSummary& x : s.starts) {
      fmt::format_to(o, "{},{},{},{},{},{}\n", s.name, x.start, x.rounds, x.evaluations, x.best_cost, x.start == s.best_start ? 1 : 0);
    }
  }
  return fmt::to_string(out);
}

std::string FormatStartsSummary(const TuneResult& r) {
  std::string s;
  for (const StageResult& st : r.stages) {
    if (st.starts.empty()) continue;
    s += fmt::format("stage {}: {} starts, best {:.6g}, median {:.6g}, worst {:.6g}\n", st.name, st.starts.size(),
                     st.SpreadBest(), st.SpreadMedian(), st.SpreadWorst());
  }
  return s;
}

std::string FormatHistoryCsv(const TuneResult& r) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "evaluation,stage,start,cost,best_so_far,outcome\n");
  double best = std::numeric_limits<double>::infinity();
  int last_stage = -1;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const HistoryRow& h = r.history[i];
    if (h.stage != last_stage) best = std::numeric_limits<double>::infinity();
    last_stage = h.stage;
    best = std::min(best, h.cost);
    fmt::format_to(o, "{},{},{},{},{},{}\n", i, r.stages[h.stage].name, h.start, h.cost, best, h.outcome);
  }
  return fmt::to_string(out);
}

}  // namespace twbmr
