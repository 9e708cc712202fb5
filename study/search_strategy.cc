#include "study/search_strategy.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

namespace twbmr {

Strategy ReadStrategy(MapReader r) {
  Strategy s;
  if (!r.Read("name", &s.name)) r.FailMissing("name");
  if (r.Read("screen", &s.screen) && !(s.screen >= 0 && s.screen < 1)) r.Fail("screen", "must be a fraction in [0, 1)");
  if (r.Read("starts", &s.starts) && s.starts < 1) r.Fail("starts", "must be >= 1");
  r.Read("halving", &s.halving);
  ReadForkSpread(r, &s.fork_spread);
  // A strategy serves any job: cutoffs are held below the default Ts's Nyquist rate.
  if (r.Has("free")) s.free = ReadFree(r.Map("free"), ControllerOptions{}.Ts);
  if (r.Has("hold")) s.hold = ReadHold(r.Map("hold"));
  const YAML::Node list = r.Node("optimizers");
  if (!list.IsSequence() || list.size() == 0) r.Fail("optimizers", "expected a non-empty list");
  double total = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader o(list[i], r.KeyPath(fmt::format("optimizers[{}]", i)), r.file());
    StrategyOptimizer so;
    o.Read("share", &so.share);
    if (!(so.share > 0)) o.Fail("share", "must be > 0");
    if (o.Has("max_evals")) o.Fail("max_evals", "a strategy's optimizer spends its `share` of the problem's budget");
    so.spec = ReadOptimizer(o);  // the job's optimizer keys, as a stage reads them
    total += so.share;
    s.optimizers.push_back(so);
  }
  for (StrategyOptimizer& o : s.optimizers) o.share /= total;
  r.Finish();
  return s;
}

Strategy LoadStrategy(const std::string& file, const std::string& name) {
  MapReader root(LoadYamlFile(file), "", file);
  const YAML::Node list = root.Node("strategies");
  std::string have;
  for (std::size_t i = 0; list.IsSequence() && i < list.size(); ++i) {
    Strategy s = ReadStrategy(MapReader(list[i], fmt::format("strategies[{}]", i), file));
    if (s.name == name) return s;
    have += (have.empty() ? "" : ", ") + s.name;
  }
  throw InputError(file + ": strategies: no strategy named '" + name + "' (the file has: " + have + ")");
}

StageSpec Posed(const StageSpec& stage, const Strategy& s, long budget) {
  StageSpec posed = stage;
  for (const GainBound& b : s.free) {
    bool replaced = false;
    for (GainBound& own : posed.free) {
      if (own.gain_index == b.gain_index) own = b, replaced = true;
    }
    if (!replaced) posed.free.push_back(b);
  }
  for (const GainHold& h : s.hold) {
    posed.free.erase(std::remove_if(posed.free.begin(), posed.free.end(),
                                    [&](const GainBound& b) { return b.gain_index == h.gain_index; }),
                     posed.free.end());
    posed.hold.push_back(h);
  }
  posed.starts = s.starts;
  posed.halving = s.halving;
  posed.fork_spread = s.fork_spread;  // the strategy's, not the stage's: strategies compare searches
  const long screen = static_cast<long>(s.screen * budget);
  const long per_start = (budget - screen) / s.starts;
  posed.screen = s.screen > 0 ? static_cast<int>(budget - per_start * s.starts) : 0;
  posed.optimizers.clear();
  long given = 0;
  for (std::size_t i = 0; i < s.optimizers.size(); ++i) {
    OptimizerSpec o = s.optimizers[i].spec;
    const bool last = i + 1 == s.optimizers.size();
    o.max_evals = static_cast<int>(last ? per_start - given : static_cast<long>(s.optimizers[i].share * per_start));
    given += o.max_evals;
    posed.optimizers.push_back(o);
  }
  return posed;
}

std::string SweepDefaultStrategy(const std::string& file, const std::string& job_path, const std::string& stage) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(file, error) || !fs::exists(job_path, error)) return "";
  const YAML::Node root = LoadYamlFile(file);
  if (!root["sweep_strategy"] || !root["problems"].IsSequence()) return "";
  const fs::path job = fs::weakly_canonical(job_path);
  for (const YAML::Node& p : root["problems"]) {
    if (!p["bound"] || !p["job"] || !p["stage"] || p["stage"].Scalar() != stage) continue;
    const fs::path named = fs::weakly_canonical(fs::path(file).parent_path() / p["job"].Scalar(), error);
    if (!error && named == job) return root["sweep_strategy"].Scalar();
  }
  return "";
}

}  // namespace twbmr
