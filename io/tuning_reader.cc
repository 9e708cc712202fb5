#include "io/tuning_reader.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/gain_set.h"
#include "io/job_reader.h"

namespace twbmr {
namespace {

void RequireMetric(MapReader& r, const std::string& key) {
  if (!IsMetricName(key)) r.Fail(key, "unknown metric (known: settle_all, settle_alpha, itae_alpha, overshoot_alpha, peak_torque, ...)");
  if (key == "t_end") r.Fail(key, "t_end is not a cost (it does not only grow with time)");
}

Requirement ReadRequirement(MapReader r, const std::string& metric) {
  Requirement q;
  q.metric = metric;
  if (!r.Read("max", &q.max)) r.FailMissing("max");
  RequirePositive(r, "max", q.max);
  if (r.Read("weight", &q.weight)) RequireNonNegative(r, "weight", q.weight);
  if (r.Read("probability", &q.probability) && !(q.probability > 0 && q.probability <= 1)) {
    r.Fail("probability", fmt::format("must be in (0, 1], got {}", q.probability));
  }
  r.Read("goal", &q.goal);
  if (r.Read("hard", &q.hard) && q.hard && q.goal) r.Fail("hard", "a goal cannot be hard: a goal may be missed, a hard bound never");
  r.Finish();
  return q;
}

GainBound ReadGainBound(MapReader r, int gain) {
  GainBound b;
  b.gain_index = gain;
  if (!r.Read("lower", &b.lower)) r.FailMissing("lower");
  if (!r.Read("upper", &b.upper)) r.FailMissing("upper");
  RequireNonNegative(r, "lower", b.lower);
  if (!(b.upper > b.lower)) r.Fail("upper", fmt::format("must exceed lower ({}), got {}", b.lower, b.upper));
  std::string scale = "linear";
  r.Read("scale", &scale);
  if (scale != "linear" && scale != "log") r.Fail("scale", "expected linear or log, got '" + scale + "'");
  b.log_scale = scale == "log";
  if (b.log_scale && !(b.lower > 0)) r.Fail("lower", "must be > 0 on a log scale");
  r.Finish();
  return b;
}

// The free coordinate of a name: a gain, boundary_layer, eps or
// lowpass.<channel>; -1 for none.
int FreeIndex(const std::string& name) {
  if (name == "boundary_layer") return kFreeBoundaryLayer;
  if (name == "eps") return kFreeEps;
  for (int i = 0; i < kStateSize; ++i) {
    if (name == std::string("lowpass.") + kStateNames[i]) return kFreeLowpass + i;
  }
  return GainIndex(name);
}

}  // namespace

OptimizerSpec ReadOptimizer(MapReader r) {
  OptimizerSpec o;
  if (!r.Read("algorithm", &o.algorithm)) r.FailMissing("algorithm");
  o.where = r.Locate("algorithm");  // the tuner asks NLopt whether it takes it
  if (r.Read("max_evals", &o.max_evals) && o.max_evals < 1) r.Fail("max_evals", fmt::format("must be >= 1, got {}", o.max_evals));
  if (r.Read("max_time", &o.max_time)) RequireNonNegative(r, "max_time", o.max_time);
  if (r.Read("xtol_rel", &o.xtol_rel)) RequireNonNegative(r, "xtol_rel", o.xtol_rel);
  if (r.Read("population", &o.population) && o.population < 1) {
    r.Fail("population", fmt::format("must be >= 1, got {}", o.population));
  }
  if (r.Read("sigma", &o.sigma) && !(o.sigma > 0 && o.sigma <= 1)) r.Fail("sigma", fmt::format("must be in (0, 1], got {}", o.sigma));
  if (r.Read("initial_step", &o.initial_step) && !(o.initial_step > 0 && o.initial_step <= 1)) {
    r.Fail("initial_step", fmt::format("must be in (0, 1], got {}", o.initial_step));
  }
  r.Finish();
  return o;
}

void ReadForkSpread(MapReader& r, double* fork_spread) {
  if (r.Read("fork_spread", fork_spread) && !(*fork_spread >= 0 && *fork_spread <= 1)) {
    r.Fail("fork_spread", fmt::format("must be in [0, 1], got {}", *fork_spread));
  }
}

std::vector<GainBound> ReadFree(MapReader free, double Ts) {
  std::vector<GainBound> bounds;
  for (const std::string& name : free.Keys()) {
    // Beside the gains, the controller options a gain file carries.
    const int g = FreeIndex(name);
    if (g < 0) {
      free.Fail(name, "not a gain (the gains are kx kbeta c1 c2 c3 c4 c5 k1 k2 k3 k4 gamma zeta) nor boundary_layer, "
                      "eps or lowpass.<channel> (lowpass.alpha_dot, ...)");
    }
    bounds.push_back(ReadGainBound(free.Map(name), g));
    if (g == kFreeEps && !(bounds.back().lower > 0)) free.Fail(name, "eps must stay > 0: give lower > 0");
    if (g >= kFreeLowpass && !(bounds.back().lower > 0 && bounds.back().upper < NyquistRate(Ts))) {
      free.Fail(name, fmt::format("a cutoff's bounds must lie in (0, {}) Hz, below the Nyquist rate 1/(2 Ts)", NyquistRate(Ts)));
    }
  }
  if (bounds.empty()) free.Fail("", "frees no gain");
  free.Finish();
  return bounds;
}

std::vector<GainHold> ReadHold(MapReader r) {
  std::vector<GainHold> hold;
  for (const std::string& name : r.Keys()) {
    const int g = GainIndex(name);
    if (g < 0) r.Fail(name, "not a gain (the gains are kx kbeta c1 c2 c3 c4 c5 k1 k2 k3 k4 gamma zeta)");
    GainHold h{g, 0};
    r.Read(name, &h.value);
    RequireNonNegative(r, name, h.value);
    hold.push_back(h);
  }
  r.Finish();
  return hold;
}

namespace {

StageSpec ReadStage(MapReader r, const Job& job) {
  StageSpec s;
  if (!r.Read("name", &s.name)) r.FailMissing("name");
  if (!r.Has("free")) r.FailMissing("free");
  s.free = ReadFree(r.Map("free"), job.controller.Ts);
  if (r.Has("hold")) {
    MapReader held = r.Map("hold");
    s.hold = ReadHold(held);
    for (const GainHold& h : s.hold) {
      for (const GainBound& b : s.free) {
        if (b.gain_index == h.gain_index) held.Fail(kGainNames[h.gain_index], "is free in this stage too: hold it or free it");
      }
    }
  }
  if (!r.Has("cost")) r.FailMissing("cost");
  s.cost = ReadCost(r.Map("cost"), job);
  if (!r.Has("optimizers")) r.FailMissing("optimizers");
  const YAML::Node list = r.Node("optimizers");
  if (!list.IsSequence() || list.size() == 0) r.Fail("optimizers", "expected a non-empty list, got " + Describe(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    s.optimizers.push_back(ReadOptimizer(MapReader(list[i], r.KeyPath(fmt::format("optimizers[{}]", i)), r.file())));
  }
  if (r.Read("starts", &s.starts) && s.starts < 1) r.Fail("starts", fmt::format("must be >= 1, got {}", s.starts));
  r.Read("halving", &s.halving);
  ReadForkSpread(r, &s.fork_spread);
  if (r.Read("start_spread", &s.start_spread) && !(s.start_spread > 0 && s.start_spread <= 1)) {
    r.Fail("start_spread", fmt::format("must be in (0, 1], got {}", s.start_spread));
  }
  if (r.Read("screen", &s.screen) && s.screen != 0 && s.screen < s.starts) {
    r.Fail("screen", fmt::format("must be 0 or at least starts ({}), got {}", s.starts, s.screen));
  }
  r.Finish();
  return s;
}

// samples, aggregate and cvar_alpha of a robust cost (docs/model.md §11).
void ReadRobustness(MapReader& r, const Job& job, CostSpec* c) {
  if (r.Read("samples", &c->samples)) {
    if (!job.uncertainty) r.Fail("samples", "the job has no uncertainty: section to draw plants from");
    if (c->samples < 1 || c->samples > job.uncertainty->samples) {
      r.Fail("samples", fmt::format("must be from 1 to uncertainty.samples ({}), got {}", job.uncertainty->samples, c->samples));
    }
  }
  std::string aggregate = "mean";
  if (r.Read("aggregate", &aggregate) && c->samples == 0) r.Fail("aggregate", "aggregates plant samples: give samples too");
  if (aggregate == "mean") {
    c->aggregate = Aggregate::kMean;
  } else if (aggregate == "worst") {
    c->aggregate = Aggregate::kWorst;
  } else if (aggregate == "cvar") {
    c->aggregate = Aggregate::kCvar;
  } else {
    r.Fail("aggregate", "expected mean, worst or cvar, got '" + aggregate + "'");
  }
  if (r.Read("cvar_alpha", &c->cvar_alpha) && !(c->cvar_alpha > 0 && c->cvar_alpha <= 1)) {
    r.Fail("cvar_alpha", fmt::format("must be in (0, 1], got {}", c->cvar_alpha));
  }
}

}  // namespace

CostSpec ReadCost(MapReader r, const Job& job) {
  CostSpec c;
  if (!r.Has("scenarios")) r.FailMissing("scenarios");
  c.scenarios = ReadNameList(r, "scenarios");
  for (std::size_t i = 0; i < c.scenarios.size(); ++i) {
    const std::string& name = c.scenarios[i];
    if (!job.FindScenario(name)) r.Fail("scenarios", "no scenario named '" + name + "' in the job");
    // Twice would weigh it twice without saying so: weights say that.
    if (std::find(c.scenarios.begin(), c.scenarios.begin() + static_cast<std::ptrdiff_t>(i), name) != c.scenarios.begin() + static_cast<std::ptrdiff_t>(i)) {
      r.Fail("scenarios", "scenario '" + name + "' is listed twice (give it a weight instead)");
    }
  }
  if (r.Has("weights")) {
    const YAML::Node w = r.Node("weights");
    if (!w.IsSequence() || w.size() != c.scenarios.size()) r.Fail("weights", "expected one weight per scenario");
    for (const YAML::Node& x : w) {
      double v = -1;
      try {
        v = x.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!(v >= 0) || !std::isfinite(v)) {
        throw InputError(Where(r.file(), x) + ": " + r.KeyPath("weights") + ": expected a weight >= 0, got " + Describe(x));
      }
      c.scenario_weights.push_back(v);
    }
  }
  if (r.Has("terms")) {
    MapReader t = r.Map("terms");
    for (const std::string& metric : t.Keys()) {
      RequireMetric(t, metric);
      CostTerm term{metric, 1.0};
      t.Read(metric, &term.weight);
      RequireNonNegative(t, metric, term.weight);
      c.terms.push_back(term);
    }
    t.Finish();
  }
  if (r.Has("requirements")) {
    MapReader q = r.Map("requirements");
    for (const std::string& metric : q.Keys()) {
      RequireMetric(q, metric);
      c.requirements.push_back(ReadRequirement(q.Map(metric), metric));
    }
    q.Finish();
  }
  if (c.terms.empty() && c.requirements.empty()) r.Fail("terms", "a cost needs at least one term or requirement");
  std::string combine = "sum";
  r.Read("combine", &combine);
  if (combine != "sum" && combine != "worst") r.Fail("combine", "expected sum or worst, got '" + combine + "'");
  c.combine = combine == "sum" ? Combine::kSum : Combine::kWorst;
  if (r.Read("failure_penalty", &c.failure_penalty)) RequirePositive(r, "failure_penalty", c.failure_penalty);
  ReadRobustness(r, job, &c);
  if (r.Has("bands")) {
    MapReader b = r.Map("bands");
    if (b.Read("position", &c.bands.position)) RequirePositive(b, "position", c.bands.position);
    if (b.Read("speed", &c.bands.speed)) RequirePositive(b, "speed", c.bands.speed);
    if (b.Read("angle", &c.bands.angle)) RequirePositive(b, "angle", c.bands.angle);
    b.Finish();
  }
  r.Finish();
  return c;
}

TuningSpec ReadTuning(MapReader r, const Job& job) {
  TuningSpec t;
  int seed = 1;
  if (r.Read("seed", &seed) && seed < 0) r.Fail("seed", fmt::format("must be >= 0, got {}", seed));
  t.seed = static_cast<unsigned long>(seed);
  if (!r.Has("stages")) r.FailMissing("stages");
  const YAML::Node list = r.Node("stages");
  if (!list.IsSequence() || list.size() == 0) r.Fail("stages", "expected a non-empty list of stages, got " + Describe(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const MapReader stage(list[i], r.KeyPath(fmt::format("stages[{}]", i)), r.file());
    t.stages.push_back(ReadStage(stage, job));
    // Checkpoints, reports and sweeps (--stage) name stages: two of one name
    // could not be told apart.
    for (std::size_t j = 0; j < i; ++j) {
      if (t.stages[j].name == t.stages[i].name) {
        stage.Fail("name", fmt::format("a stage named '{}' is stages[{}] already", t.stages[i].name, j));
      }
    }
  }
  r.Finish();
  return t;
}

std::vector<Scenario> ResolveScenarios(const Job& job, const CostSpec& cost) {
  std::vector<Scenario> out;
  std::vector<PlantDraw> drawn;
  for (int j = 0; j < cost.samples; ++j) drawn.push_back(DrawParameters(*job.uncertainty, job.plant, j, Stream::kTuning));
  for (const std::string& name : cost.scenarios) {
    const Scenario& sc = *job.FindScenario(name);
    if (cost.samples == 0) out.push_back(sc);
    for (int j = 0; j < cost.samples; ++j) out.push_back(SampleScenario(sc, drawn[j], j, Stream::kTuning));
  }
  return out;
}

}  // namespace twbmr
