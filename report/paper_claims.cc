#include "report/paper_claims.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/sliding_linearisation.h"
#include "io/compare_file.h"
#include "io/csv_columns.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

const RunMetrics* Find(const Job& job, const std::vector<RunMetrics>& m, const std::string& name) {
  for (std::size_t i = 0; i < job.scenarios.size(); ++i) {
    if (job.scenarios[i].name == name) return &m[i];
  }
  return nullptr;
}

const char* YesNo(bool met) { return met ? "yes" : "no"; }

// Stays up and inside every band before the run ends.
bool StaysUpAndSettles(const RunMetrics& r) { return !Failed(r.outcome) && r.settle_all < r.t_end; }

// The largest of the claim's metrics of a run.
double LatestOf(const Claim& c, const RunMetrics& r) {
  double v = -std::numeric_limits<double>::infinity();
  for (const std::string& m : c.metrics) v = std::max(v, MetricByName(r, m));
  return v;
}

std::string WithUnit(double value, const Claim& c) {
  return fmt::format("{:.{}f}", value, c.digits) + (c.unit.empty() ? "" : " " + c.unit);
}

// A comparison study's verdict on "controller is lower than versus in metric".
std::string StudyRow(const Claim& c) {
  if (!std::filesystem::exists(c.study)) {
    return fmt::format("| {} | {} | no study at `{}` (`twbmr compare`) | not shown |\n", c.claim, c.paper, c.study);
  }
  const CompareStudy study = ReadCompareStudy(c.study);
  const CompareStudy::Row* row = study.Find(c.study_metric);
  const CompareStudy::Cell* a = row ? row->Find(c.controller) : nullptr;
  const CompareStudy::Cell* b = row ? row->Find(c.versus) : nullptr;
  if (!a || !b) return fmt::format("| {} | {} | `{}` has no {} of {} and {} | not shown |\n", c.claim, c.paper, c.study, c.study_metric, c.controller, c.versus);
  const bool apart = row->p < 0.05;
  const char* verdict = !apart ? "not shown (p >= 0.05)" : a->median < b->median ? "yes" : "no: the other way round";
  return fmt::format("| {} | {} | median {} [{}, {}] vs {} [{}, {}] over {} seeds each, Mann-Whitney p = {:.3g} | {} |\n",
                     c.claim, c.paper, WithUnit(a->median, c), WithUnit(a->low, c), WithUnit(a->high, c),
                     WithUnit(b->median, c), WithUnit(b->low, c), WithUnit(b->high, c), study.seeds, row->p, verdict);
}

}  // namespace

std::string Verdicts(const ClaimsFile& claims, const Job& job, const Gains& g, const std::vector<RunMetrics>& m) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "| claim | paper | twbmr | met |\n|---|---|---|---|\n");
  bool compares_hsmc = false;
  for (const Claim& c : claims.claims) {
    if (c.kind == Claim::Kind::kStudy) {
      fmt::format_to(o, "{}", StudyRow(c));
      continue;
    }
    const RunMetrics* r = Find(job, m, c.scenario);
    if (!r) continue;
    switch (c.kind) {
      case Claim::Kind::kAtMost: {
        const double v = LatestOf(c, *r);
        fmt::format_to(o, "| {} | {} | {} | {} |\n", c.claim, c.paper, WithUnit(v, c), YesNo(v <= c.at_most));
        break;
      }
      case Claim::Kind::kSettles:
        fmt::format_to(o, "| {} | {} | {}, settles by {:.3f} s | {} |\n", c.claim, c.paper, OutcomeName(r->outcome),
                       r->settle_all, YesNo(StaysUpAndSettles(*r)));
        break;
      case Claim::Kind::kStudy:
        break;
      case Claim::Kind::kBelow: {
        const RunMetrics* other = Find(job, m, c.below);
        if (!other) break;
        const double a = MetricByName(*r, c.metrics[0]), b = MetricByName(*other, c.metrics[0]);
        fmt::format_to(o, "| {} | {} | {} vs {} | {} |\n", c.claim, c.paper, WithUnit(a, c), WithUnit(b, c),
                       YesNo(a < b));
        const Scenario* x = job.FindScenario(c.scenario);
        const Scenario* y = job.FindScenario(c.below);
        compares_hsmc = compares_hsmc || x->controller.type != y->controller.type;
        break;
      }
    }
  }
  if (compares_hsmc && g.c2 == 0 && g.c4 == 0) {
    fmt::format_to(o, "\nWith c2 = c4 = 0 the two controllers are identical: the comparison confirms nothing.\n");
  }
  return fmt::to_string(out);
}

namespace {

// One row of poles/tilt.csv (twbmr poles --tilts): the fastest linear
// placement from that initial tilt within the overshoot bound.
struct TiltRow {
  double tilt, settle, overshoot_ratio, rho, singular_rho;
};

std::vector<TiltRow> ReadTilts(const std::string& path) {
  const std::array<const char*, 5> columns = {"tilt", "fastest_settle", "fastest_overshoot_ratio", "fastest_rho",
                                              "singular_rho"};
  std::vector<TiltRow> rows;
  for (const CsvRow<5>& r : ReadCsvColumns(path, columns)) {
    double v[5];
    for (int i = 0; i < 5; ++i) v[i] = CsvNumber(r.cells[i], path, r.line, columns[i]);
    rows.push_back({v[0], v[1], v[2], v[3], v[4]});
  }
  return rows;
}

// The tightest overshoot bound of pareto/sweep.csv (twbmr sweep) at which
// some set of the sweep settles by `settle`; nan when none does.
double TightestBoundSettlingBy(const std::string& path, double settle, double* loosest) {
  const std::array<const char*, 3> columns = {"overshoot_alpha_max", "stays_up", "front_settle_all"};
  double tightest = std::nan("");
  *loosest = std::nan("");
  for (const CsvRow<3>& r : ReadCsvColumns(path, columns)) {
    const double bound = CsvNumber(r.cells[0], path, r.line, columns[0]);
    const double front = CsvNumber(r.cells[2], path, r.line, columns[2]);
    if (!(*loosest >= bound)) *loosest = bound;
    if (front <= settle && !(tightest <= bound)) tightest = bound;
  }
  return tightest;
}

}  // namespace

// Why a set misses the limit's claims, with the figures of the runs of this
// report and of the sweeps beside it (when scripts/paper.sh left them). The
// reasoning is docs/tuning.md's, "Why balancing from 1 rad is out of reach".
std::string LimitAnalysis(const ClaimsFile& claims, const Job& job, const std::vector<RunMetrics>& m,
                          const std::string& dir) {
  if (!claims.limit) return "";
  const ClaimLimit& limit = *claims.limit;
  const RunMetrics* b = Find(job, m, limit.scenario);
  if (!b || (BalanceSettle(*b) <= limit.settle && b->overshoot_alpha <= limit.overshoot)) return "";
  const double tilt = job.FindScenario(limit.scenario)->initial[kAlpha];
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "\n**Not reproduced: `{}` from {} rad, settling by about {} s with about {} rad of overshoot.** "
                    "This set settles in {:.2f} s with {:.2f} rad. The fast placements of the linearised balancing "
                    "loop need rho = gamma/zeta near A/B, where the denominator of u1 vanishes, and A/B falls with "
                    "the tilt: {:.3f} upright, {:.3f} at {} rad (docs/tuning.md, \"Why balancing from 1 rad is out "
                    "of reach\").\n",
                 limit.scenario, tilt, limit.settle, limit.overshoot, BalanceSettle(*b), b->overshoot_alpha,
                 SingularRho(job.plant, 0.0), SingularRho(job.plant, tilt), tilt);
  const std::string tilts = dir + "/poles/tilt.csv";
  if (std::filesystem::exists(tilts)) {
    fmt::format_to(o, "\nThe fastest linear placement from each initial tilt, bands and overshoot bound scaled with "
                      "the tilt (`twbmr poles --tilts`, `poles/tilt.csv`):\n\n"
                      "| tilt (rad) | settles in (s) | overshoot / tilt | rho | A/B at the tilt |\n|---:|---:|---:|---:|---:|\n");
    for (const TiltRow& r : ReadTilts(tilts)) {
      fmt::format_to(o, "| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", r.tilt, r.settle, r.overshoot_ratio, r.rho,
                     r.singular_rho);
    }
  }
  const std::string sweep = dir + "/pareto/sweep.csv";
  if (std::filesystem::exists(sweep)) {
    double loosest = 0;
    const double tightest = TightestBoundSettlingBy(sweep, limit.settle, &loosest);
    if (std::isnan(tightest)) {
      fmt::format_to(o, "\nThe overshoot sweep (`pareto/sweep.csv`) found no set that settles by {} s with an "
                        "overshoot bound up to {} rad.\n", limit.settle, loosest);
    } else {
      fmt::format_to(o, "\nThe overshoot sweep (`pareto/sweep.csv`) found sets that settle by {} s only from the "
                        "overshoot bound {} rad on.\n", limit.settle, tightest);
    }
  }
  return fmt::to_string(out);
}

}  // namespace twbmr
