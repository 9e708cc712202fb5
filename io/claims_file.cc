#include "io/claims_file.h"

#include <filesystem>

#include <fmt/format.h>

#include "io/yaml_reader.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

// A claim about a comparison of tuned controllers (twbmr compare).
Claim ReadStudyClaim(MapReader r, Claim c, const std::string& claims_file) {
  c.kind = Claim::Kind::kStudy;
  r.Read("study", &c.study);
  const std::filesystem::path folder = std::filesystem::path(claims_file).parent_path();
  c.study = (folder / c.study).lexically_normal().string();
  if (!r.Read("metric", &c.study_metric)) r.FailMissing("metric");
  if (!r.Read("controller", &c.controller)) r.FailMissing("controller");
  if (!r.Read("versus", &c.versus)) r.FailMissing("versus");
  r.Read("unit", &c.unit);
  if (r.Read("digits", &c.digits) && (c.digits < 0 || c.digits > 17)) {
    r.Fail("digits", fmt::format("must be from 0 to 17, got {}", c.digits));
  }
  r.Finish();
  return c;
}

Claim ReadClaim(MapReader r, const std::string& claims_file) {
  Claim c;
  if (!r.Read("claim", &c.claim)) r.FailMissing("claim");
  if (!r.Read("paper", &c.paper)) r.FailMissing("paper");
  if (r.Has("study")) return ReadStudyClaim(r, c, claims_file);
  if (!r.Read("scenario", &c.scenario)) r.FailMissing("scenario");
  bool settles = false;
  const bool has_settles = r.Read("settles", &settles);
  const bool has_below = r.Read("below", &c.below);
  const bool has_latest = r.Has("latest_of");
  if (has_settles + has_below + has_latest != 1) {
    r.Fail("claim", "give exactly one of latest_of (with at_most), below (with metric) or settles: true");
  }
  if (has_settles) {
    if (!settles) r.Fail("settles", "only `settles: true` is a claim");
    c.kind = Claim::Kind::kSettles;
  } else if (has_below) {
    c.kind = Claim::Kind::kBelow;
    std::string metric;
    if (!r.Read("metric", &metric)) r.FailMissing("metric");
    c.metrics = {metric};
  } else {
    c.metrics = ReadNameList(r, "latest_of");
    if (!r.Read("at_most", &c.at_most)) r.FailMissing("at_most");
  }
  for (const std::string& m : c.metrics) {
    if (!IsMetricName(m)) r.Fail(has_below ? "metric" : "latest_of", "unknown metric '" + m + "'");
  }
  r.Read("unit", &c.unit);
  if (r.Read("digits", &c.digits) && (c.digits < 0 || c.digits > 17)) {
    r.Fail("digits", fmt::format("must be from 0 to 17, got {}", c.digits));
  }
  r.Finish();
  return c;
}

}  // namespace

ClaimsFile ReadClaimsFile(const std::string& path) {
  MapReader root(LoadYamlFile(path), "", path);
  ClaimsFile f;
  f.file = path;
  const YAML::Node list = root.Node("claims");
  if (!list.IsSequence() || list.size() == 0) root.Fail("claims", "expected a non-empty list of claims");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = fmt::format("claims[{}]", i);
    if (!list[i].IsMap()) throw InputError(Where(path, list[i]) + ": " + at + ": expected a mapping");
    f.claims.push_back(ReadClaim(MapReader(list[i], at, path), path));
  }
  if (root.Has("limit")) {
    MapReader l = root.Map("limit");
    ClaimLimit limit;
    if (!l.Read("scenario", &limit.scenario)) l.FailMissing("scenario");
    if (!l.Read("settle", &limit.settle)) l.FailMissing("settle");
    if (!l.Read("overshoot", &limit.overshoot)) l.FailMissing("overshoot");
    RequirePositive(l, "settle", limit.settle);
    RequirePositive(l, "overshoot", limit.overshoot);
    l.Finish();
    f.limit = limit;
  }
  root.Finish();
  return f;
}

}  // namespace twbmr
