#include "report/paper_claims.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/sliding_linearisation.h"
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

// The paper's claims (its Section 4), quoted: the targets its verdicts hold a
// run of the scenario of that name against.
constexpr double kPaperSettle = 3.0;      // s, "within about 3 s"
constexpr double kPaperOvershoot = 0.4;   // rad, "overshoot about 0.4 rad"

const char* YesNo(bool met) { return met ? "yes" : "no"; }

// Stays up and inside every band before the run ends.
bool StaysUpAndSettles(const RunMetrics& r) { return !Failed(r.outcome) && r.settle_all < r.t_end; }

}  // namespace

// The paper's claims hold for the paper's cases: a job whose `balance`
// starts from rest at alpha(0) = 1 rad (docs/model.md §6). Other jobs get no verdicts.
bool HasThePapersCases(const Job& job) {
  const Scenario* b = job.FindScenario("balance");
  if (!b) return false;
  State start = State::Zero();
  start[kAlpha] = 1;
  return b->initial == start;
}

std::string Verdicts(const Job& job, const Gains& g, const std::vector<RunMetrics>& m) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "| claim (paper) | paper | twbmr | met |\n|---|---|---|---|\n");
  if (const RunMetrics* b = Find(job, m, "balance")) {
    const double settle = BalanceSettle(*b);
    fmt::format_to(o, "| balance: x, v, alpha in their bands by | about {} s | {:.3f} s | {} |\n", kPaperSettle, settle,
                   YesNo(settle <= kPaperSettle));
    fmt::format_to(o, "| balance: alpha overshoot | about {} rad | {:.3f} rad | {} |\n", kPaperOvershoot,
                   b->overshoot_alpha, YesNo(b->overshoot_alpha <= kPaperOvershoot));
  }
  if (const RunMetrics* t = Find(job, m, "track")) {
    const double settle = std::max(t->signal[kSigEx].settle, t->signal[kSigEy].settle);
    fmt::format_to(o, "| track: e_x, e_y in their bands by | about {} s | {:.3f} s | {} |\n", kPaperSettle, settle,
                   YesNo(settle <= kPaperSettle));
  }
  for (const char* sc : {"robust_dist", "robust_payload"}) {
    if (const RunMetrics* r = Find(job, m, sc)) {
      fmt::format_to(o, "| {}: stays up and settles | stable | {}, settles by {:.3f} s | {} |\n", sc,
                     OutcomeName(r->outcome), r->settle_all, YesNo(StaysUpAndSettles(*r)));
    }
  }
  const RunMetrics* f = Find(job, m, "compare");
  const RunMetrics* h = Find(job, m, "compare_hsmc");
  if (f && h) {
    const bool faster = f->signal[kSigAlpha].settle < h->signal[kSigAlpha].settle;
    const bool less = f->overshoot_alpha < h->overshoot_alpha;
    fmt::format_to(o, "| compare: FTSMC settles alpha faster than HSMC | faster | {:.3f} s vs {:.3f} s | {} |\n",
                   f->signal[kSigAlpha].settle, h->signal[kSigAlpha].settle, YesNo(faster));
    fmt::format_to(o, "| compare: FTSMC overshoots less than HSMC | less | {:.4f} vs {:.4f} rad | {} |\n",
                   f->overshoot_alpha, h->overshoot_alpha, YesNo(less));
    if (g.c2 == 0 && g.c4 == 0) fmt::format_to(o, "\nWith c2 = c4 = 0 the two controllers are identical: the comparison confirms nothing.\n");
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

// Why a set misses the balance claim, with the figures of the runs of this
// report and of the sweeps beside it (when scripts/paper.sh left them).
std::string BalanceLimit(const Job& job, const std::vector<RunMetrics>& m, const std::string& dir) {
  const RunMetrics* b = Find(job, m, "balance");
  if (!b || (BalanceSettle(*b) <= kPaperSettle && b->overshoot_alpha <= kPaperOvershoot)) return "";
  const double tilt = job.FindScenario("balance")->initial[kAlpha];
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "\n**Not reproduced: balancing from {} rad by about {} s with about {} rad of overshoot.** "
                    "This set settles in {:.2f} s with {:.2f} rad. On its sliding manifold the balancing loop, "
                    "linearised upright, is third order, s^3 + a2 s^2 + a1 s + a0 with a1 = rho m_p g L / (A - B rho), "
                    "a0 = kx a1, a2 = (c3 A - B rho kx) / (A - B rho), rho = gamma/zeta, A = R a11 + a12, "
                    "B = R a12 + a22, and kx, rho and c3 place its poles anywhere. But the fast placements need rho "
                    "near A/B, where the denominator of u1 vanishes, and A/B falls with the tilt (a12 = m_p L "
                    "cos(alpha)): {:.3f} upright, {:.3f} at {} rad.\n",
                 tilt, kPaperSettle, kPaperOvershoot, BalanceSettle(*b), b->overshoot_alpha, SingularRho(job.plant, 0.0),
                 SingularRho(job.plant, tilt), tilt);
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
    const double tightest = TightestBoundSettlingBy(sweep, kPaperSettle, &loosest);
    if (std::isnan(tightest)) {
      fmt::format_to(o, "\nThe overshoot sweep (`pareto/sweep.csv`) found no set that settles by {} s with an "
                        "overshoot bound up to {} rad.\n", kPaperSettle, loosest);
    } else {
      fmt::format_to(o, "\nThe overshoot sweep (`pareto/sweep.csv`) found sets that settle by {} s only from the "
                        "overshoot bound {} rad on.\n", kPaperSettle, tightest);
    }
  }
  return fmt::to_string(out);
}

}  // namespace twbmr
