#include "io/job_template.h"

#include <yaml-cpp/yaml.h>

#include "core/controller.h"
#include "core/gains.h"
#include "core/plant_params.h"
#include "io/job_keys.h"
#include "io/yaml_writer.h"

namespace twbmr {
namespace {

// "unit: meaning" of a documented key, as the comment beside it.
std::string Note(const std::string& place, const std::string& key) {
  const JobKey* k = FindJobKey(place, key);
  if (!k) return "";
  return (k->unit.empty() ? "" : "[" + k->unit + "] ") + k->meaning;
}

template <class V>
void Entry(YAML::Emitter& out, const std::string& place, const std::string& key, const V& value) {
  out << YAML::Key << key << YAML::Value << value << YAML::Comment(Note(place, key));
}

void EmitPlant(YAML::Emitter& out) {
  const PlantParams p;
  out << YAML::Key << "plant" << YAML::Comment(Note("", "plant")) << YAML::Value << YAML::BeginMap;
  for (int i = 0; i < kNumPlantParams; ++i) Entry(out, "plant", kPlantParamNames[i], YamlFloat{PlantParamAt(p, i)});
  out << YAML::EndMap;
}

void EmitController(YAML::Emitter& out) {
  const ControllerOptions c;
  out << YAML::Key << "controller" << YAML::Comment(Note("", "controller")) << YAML::Value << YAML::BeginMap;
  Entry(out, "controller", "type", "ftsmc");
  Entry(out, "controller", "Ts", YamlFloat{c.Ts});
  Entry(out, "controller", "substeps", c.substeps);
  Entry(out, "controller", "q1", c.q1);
  Entry(out, "controller", "p1", c.p1);
  Entry(out, "controller", "q2", c.q2);
  Entry(out, "controller", "p2", c.p2);
  Entry(out, "controller", "eps", YamlFloat{c.eps});
  // A boundary layer: sgn(S) itself would chatter at the torque limit.
  Entry(out, "controller", "boundary_layer", YamlFloat{0.05});
  Entry(out, "controller", "torque_limit", YAML::Null);
  out << YAML::EndMap;
}

// The starting set of configs/paper.yaml (docs/tuning.md, "The starting gain set").
void EmitGains(YAML::Emitter& out) {
  const double start[kNumGains] = {0.72, 3.3, 0.0125, 0.012, 3.4, 0.0157, 2.07, 11.8, 1.04, 1.28, 14.6, 0.138, 0.14};
  out << YAML::Key << "gains" << YAML::Comment(Note("", "gains")) << YAML::Value << YAML::BeginMap;
  for (int i = 0; i < kNumGains; ++i) Entry(out, "gains", kGainNames[i], YamlFloat{start[i]});
  out << YAML::EndMap;
}

void EmitScenarios(YAML::Emitter& out) {
  const std::string s = "scenarios[]";
  out << YAML::Key << "scenarios" << YAML::Comment(Note("", "scenarios")) << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  Entry(out, s, "name", "balance");
  Entry(out, s, "duration", YamlFloat{10});
  out << YAML::Key << "initial" << YAML::Comment(Note(s, "initial")) << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "alpha" << YAML::Value << YamlFloat{1} << YAML::EndMap;
  out << YAML::Key << "reference" << YAML::Comment(Note(s, "reference")) << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "type" << YAML::Value << "hold" << YAML::EndMap;
  out << YAML::EndMap << YAML::EndSeq;
}

void EmitTuning(YAML::Emitter& out) {
  const std::string st = "tuning.stages[]";
  out << YAML::Key << "tuning" << YAML::Comment(Note("", "tuning")) << YAML::Value << YAML::BeginMap;
  Entry(out, "tuning", "seed", 1);
  out << YAML::Key << "stages" << YAML::Comment(Note("tuning", "stages")) << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  Entry(out, st, "name", "balancing");
  out << YAML::Key << "free" << YAML::Comment(Note(st, "free")) << YAML::Value << YAML::BeginMap;
  const struct { const char* gain; double lower, upper; } free[] = {
      {"kx", 0.1, 5}, {"c3", 0.5, 20}, {"c4", 0.001, 5}, {"k1", 0.01, 50}, {"k2", 0.1, 50}, {"gamma", 0.01, 2}, {"zeta", 0.01, 2}};
  for (const auto& f : free) {
    out << YAML::Key << f.gain << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "lower" << YAML::Value
        << YamlFloat{f.lower} << YAML::Key << "upper" << YAML::Value << YamlFloat{f.upper} << YAML::Key << "scale"
        << YAML::Value << "log" << YAML::EndMap;
  }
  out << YAML::EndMap;
  // Settling and a smooth torque are asked for, not only rewarded: a set that
  // never settles or chatters pays past its bound.
  out << YAML::Key << "cost" << YAML::Comment(Note(st, "cost")) << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "scenarios" << YAML::Value << YAML::Flow << YAML::BeginSeq << "balance" << YAML::EndSeq;
  out << YAML::Key << "terms" << YAML::Comment(Note(st + ".cost", "terms")) << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "settle_all" << YAML::Value << YamlFloat{1} << YAML::Key << "itae_alpha" << YAML::Value
      << YamlFloat{0.5} << YAML::EndMap;
  out << YAML::Key << "requirements" << YAML::Comment(Note(st + ".cost", "requirements")) << YAML::Value << YAML::Flow
      << YAML::BeginMap;
  // The overshoot is a goal: a set may settle well and still swing past it,
  // which tune says without failing.
  const struct { const char* metric; double max, weight; bool goal; } required[] = {
      {"settle_all", 6, 100, false}, {"overshoot_alpha", 0.5, 10, true}, {"chatter_u1", 300, 10, false}};
  for (const auto& q : required) {
    out << YAML::Key << q.metric << YAML::Value << YAML::BeginMap << YAML::Key << "max" << YAML::Value
        << YamlFloat{q.max} << YAML::Key << "weight" << YAML::Value << YamlFloat{q.weight};
    if (q.goal) out << YAML::Key << "goal" << YAML::Value << true;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "optimizers" << YAML::Comment(Note(st, "optimizers")) << YAML::Value << YAML::BeginSeq;
  for (const auto& [algorithm, evals] : {std::pair{"GN_CRS2_LM", 1000}, std::pair{"LN_SBPLX", 500}}) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "algorithm" << YAML::Value << algorithm << YAML::Key
        << "max_evals" << YAML::Value << evals << YAML::EndMap;
  }
  out << YAML::EndSeq;
  Entry(out, st, "starts", 2);
  out << YAML::EndMap << YAML::EndSeq << YAML::EndMap;
}

}  // namespace

std::string FormatJobTemplate() {
  YAML::Emitter out;
  out << YAML::Comment("A twbmr job to start from (twbmr template). docs/jobs.md lists every key;\n"
                       "twbmr simulate JOB runs its scenario, twbmr tune JOB tunes its stage.")
      << YAML::Newline;
  out << YAML::BeginMap;
  EmitPlant(out);
  EmitController(out);
  EmitGains(out);
  EmitScenarios(out);
  EmitTuning(out);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}


}  // namespace twbmr
