// A claims file (`twbmr report --claims FILE`): what a publication says a
// controller reaches, claim by claim, so that a report can hold a set's runs
// against it. configs/paper_claims.yaml holds the paper's (its Section 4).
//
//   claims:
//     - claim: "balance: alpha overshoot"   # the row's text
//       paper: about 0.4 rad                # what the publication says
//       scenario: balance                   # the run it is about
//       latest_of: [overshoot_alpha]        # the largest of these metrics ...
//       at_most: 0.4                        # ... meets the claim when at most this
//       unit: rad
//     - {claim: ..., paper: stable, scenario: robust_dist, settles: true}   # stays up and settles
//     - {claim: ..., paper: less, scenario: compare, below: compare_hsmc,   # the metric of scenario is
//        metric: overshoot_alpha, unit: rad, digits: 4}                     # below that of `below`
//     - {claim: ..., paper: faster, study: ../reports/paper/compare/compare.yaml,   # a comparison of
//        metric: compare.settle_alpha, controller: ftsmc, versus: hsmc}           # tuned controllers
//        # (twbmr compare; the path from this file's folder): the controller's median is below the
//        # other's and the Mann-Whitney test tells them apart (p < 0.05)
//   limit: {scenario: balance, settle: 3.0, overshoot: 0.4}  # why a set misses these
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace twbmr {

struct Claim {
  enum class Kind { kAtMost, kSettles, kBelow, kStudy };
  Kind kind = Kind::kAtMost;
  std::string claim, paper, scenario;
  std::vector<std::string> metrics;  // kAtMost: the largest of them; kBelow: one
  double at_most = 0;
  std::string below;  // kBelow: the scenario it is compared with
  // kStudy: the comparison's compare.yaml (resolved), its metric ("cost" or
  // "SCENARIO.METRIC") and the controller said to be lower than `versus`.
  std::string study, study_metric, controller, versus;
  std::string unit;
  int digits = 3;
};

// The settling and overshoot the publication reports for one scenario: a
// set that misses them gets the analysis of why (docs/tuning.md).
struct ClaimLimit {
  std::string scenario;
  double settle = 0, overshoot = 0;
};

struct ClaimsFile {
  std::string file;
  std::vector<Claim> claims;
  std::optional<ClaimLimit> limit;
};

// InputError naming the file, line and key for anything malformed.
ClaimsFile ReadClaimsFile(const std::string& path);

}  // namespace twbmr
