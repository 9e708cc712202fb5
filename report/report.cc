#include "report/report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <filesystem>
#include <iterator>

#include <fmt/format.h>

#include "core/sliding_linearisation.h"
#include "objectives/metrics.h"
#include "io/atomic_file.h"
#include "report/fronts.h"
#include "report/gnuplot.h"
#include "base/input_error.h"
#include "io/gain_file.h"
#include "io/run_csv.h"
#include "io/csv_columns.h"
#include "report/metrics_table.h"

namespace twbmr {
namespace {

struct Figure {
  std::string file, title, script;  // script: gnuplot commands after `set output`
  std::vector<std::string> needs;   // scenarios it plots
};

std::string Csv(const std::string& scenario) { return GnuplotQuote("data/" + FileStem(scenario) + ".csv"); }

// Column numbers of the run CSV (1-based for gnuplot).
enum Col { cT = 1, cX, cY, cBeta, cAlpha, cV, cAlphaDot, cBetaDot, cU1, cU2, cTL, cTR, cEx, cEy, cEbeta, cXd, cYd };

std::string Line(const std::string& sc, int col, const std::string& title) {
  return fmt::format("{} using {}:{} with lines lw 2 title {}", Csv(sc), static_cast<int>(cT), col, GnuplotQuote(title));
}

// Torques chatter: thin lines, so that the band they fill reads as a band.
std::string ThinLine(const std::string& sc, int col, const std::string& title) {
  return fmt::format("{} using {}:{} with lines lw 0.5 title {}", Csv(sc), static_cast<int>(cT), col, GnuplotQuote(title));
}

// The wheel torques of a scenario: the whole run, and its first half second
// where the reaching phase is.
std::string TorquePanels(const std::string& sc) {
  const std::string both = ThinLine(sc, cTL, "T_L") + ", " + ThinLine(sc, cTR, "T_R");
  return "set ylabel 'torque (N m)'\nset title " + GnuplotQuote(sc) + "\nplot " + both + "\n" +
         "set title " + GnuplotQuote(sc + ", first 0.5 s") + "\nset xrange [0:0.5]\nplot " + both + "\nset xrange [*:*]\n";
}

// A scenario no figure of the paper's draws: its errors, tilt and speed,
// and torques, under its own name.
std::string ScenarioFigure(const std::string& sc) {
  return "set multiplot layout 3,1 title " + GnuplotQuote("Scenario " + sc) + "\n" +
         "set ylabel 'error (m, rad)'\nplot " + Line(sc, cEx, "e_x (m)") + ", " + Line(sc, cEy, "e_y (m)") + ", " +
         Line(sc, cEbeta, "e_beta (rad)") + "\n"
         "set ylabel 'v (m/s), alpha (rad)'\nplot " + Line(sc, cV, "v (m/s)") + ", " + Line(sc, cAlpha, "alpha (rad)") + "\n"
         "set ylabel 'torque (N m)'\nplot " + ThinLine(sc, cTL, "T_L") + ", " + ThinLine(sc, cTR, "T_R") + "\n"
         "unset multiplot\n";
}

// Dashed lines where each stage of the tuning history begins, named.
std::string StageMarks(const std::string& history_file) {
  std::string marks;
  std::string stage;
  int n = 0;
  for (const auto& row : ReadCsvColumns<2>(history_file, {"evaluation", "stage"})) {
    if (row.cells[1] == stage) continue;
    stage = row.cells[1];
    // Short stages sit close together: their names step down the graph.
    marks += fmt::format("set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 2 lc rgb 'gray40'\n"
                         "set label {1} at {0}, graph {2} offset 0.5, 0 font ',9'\n",
                         row.cells[0], GnuplotQuote(stage), 0.96 - 0.06 * (n++ % 4));
  }
  return marks;
}

// "Balancing from alpha(0) = 0.5 rad", "Tracking a 1 m/s line from (-1, -1)":
// the titles say what the job's scenario of that name does.
std::string BalanceTitle(const Job& job) {
  const Scenario* sc = job.FindScenario("balance");
  return sc ? fmt::format("Balancing from alpha(0) = {} rad", sc->initial[kAlpha]) : "";
}

std::string CompareTitle(const Job& job) {
  const Scenario* sc = job.FindScenario("compare");
  if (!sc) return "";
  return fmt::format("FTSMC against HSMC, alpha(0) = {:.4g} rad, beta(0) = {:.4g} rad", sc->initial[kAlpha], sc->initial[kBeta]);
}

// The disturbance of a scenario as its panel title: "d = 0.5 sin(20 t)".
std::string DisturbanceTitle(const Job& job, const std::string& name) {
  const Scenario* sc = job.FindScenario(name);
  if (!sc || sc->disturbance.amplitude == 0) return "no disturbance";
  return fmt::format("d = {:.4g} sin({:.4g} t) on {}", sc->disturbance.amplitude, sc->disturbance.frequency,
                     sc->disturbance.channel == Channel::kU1 ? "u1" : "u2");
}

// The true plant's body mass of a scenario: "m_p = 33 kg".
std::string PayloadTitle(const Job& job, const std::string& name) {
  const Scenario* sc = job.FindScenario(name);
  return sc ? fmt::format("m_p = {:.4g} kg", sc->plant.m_p) : "";
}

std::string TrackTitle(const Job& job) {
  const Scenario* sc = job.FindScenario("track");
  return sc ? fmt::format("Tracking a {} m/s line from ({}, {})", sc->reference.Evaluate(0).V_d, sc->initial[kX],
                          sc->initial[kY])
            : "";
}

// history_file: the tuning history in the report folder, or empty.
std::vector<Figure> PaperFigures(const Job& job, const std::string& history_file) {
  std::vector<Figure> f;
  const std::string balance = BalanceTitle(job), track = TrackTitle(job);
  f.push_back({"fig3_balance.png", "Fig. 3: " + balance,
               "set multiplot layout 2,1 title " + GnuplotQuote(balance) + "\n"
               "set ylabel 'position error (m)'\nplot " + Line("balance", cEx, "e_x") + ", " + Line("balance", cEy, "e_y") + "\n"
               "set ylabel 'v (m/s), alpha (rad)'\nplot " + Line("balance", cV, "v (m/s)") + ", " + Line("balance", cAlpha, "alpha (rad)") + "\n"
               "unset multiplot\n", {"balance"}});
  f.push_back({"fig4_track.png", "Fig. 4: " + track,
               "set multiplot layout 2,2 title " + GnuplotQuote(track) + "\n"
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset title 'path'\nplot " + Csv("track") + " using 2:3 with lines lw 2 title 'robot', " +
                   Csv("track") + " using 16:17 with lines lw 2 dt 2 title 'reference'\n"
               "set xlabel 't (s)'\nset ylabel 'error (m, rad)'\nset title 'errors'\nplot " + Line("track", cEx, "e_x (m)") + ", " + Line("track", cEy, "e_y (m)") + ", " + Line("track", cEbeta, "e_beta (rad)") + "\n"
               "set ylabel 'v (m/s)'\nset title 'speed'\nplot " + Line("track", cV, "v") + "\n"
               "set ylabel 'alpha (rad)'\nset title 'tilt'\nplot " + Line("track", cAlpha, "alpha") + "\n"
               "unset multiplot\n", {"track"}});
  for (const auto& [file, title, sc] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"fig5_disturbance.png", "Fig. 5: tracking under " + DisturbanceTitle(job, "robust_dist"), "robust_dist"},
           {"fig6_payload.png", "Fig. 6: " + DisturbanceTitle(job, "robust_payload") + " and " + PayloadTitle(job, "robust_payload"),
            "robust_payload"}}) {
    f.push_back({file, title,
                 "set multiplot layout 2,1 title " + GnuplotQuote(title) + "\n"
                 "set ylabel 'alpha (rad)'\nplot " + Line(sc, cAlpha, "alpha, " + sc) + ", " + Line("track", cAlpha, "alpha, nominal") + "\n"
                 "set ylabel 'beta (rad)'\nplot " + Line(sc, cBeta, "beta, " + sc) + ", " + Line("track", cBeta, "beta, nominal") + "\n"
                 "unset multiplot\n", {sc, "track"}});
  }
  f.push_back({"fig7_compare.png", "Fig. 7: FTSMC against HSMC with the same gains",
               "set multiplot layout 2,2 title " + GnuplotQuote(CompareTitle(job)) + "\n"
               "set ylabel 'alpha (rad)'\nset title " + GnuplotQuote(DisturbanceTitle(job, "compare")) + "\nplot " + Line("compare", cAlpha, "FTSMC") + ", " + Line("compare_hsmc", cAlpha, "HSMC") + "\n"
               "set title " + GnuplotQuote(DisturbanceTitle(job, "compare_dist")) + "\nplot " + Line("compare_dist", cAlpha, "FTSMC") + ", " + Line("compare_dist_hsmc", cAlpha, "HSMC") + "\n"
               "set ylabel 'beta (rad)'\nset title " + GnuplotQuote(DisturbanceTitle(job, "compare")) + "\nplot " + Line("compare", cBeta, "FTSMC") + ", " + Line("compare_hsmc", cBeta, "HSMC") + "\n"
               "set title " + GnuplotQuote(DisturbanceTitle(job, "compare_dist")) + "\nplot " + Line("compare_dist", cBeta, "FTSMC") + ", " + Line("compare_dist_hsmc", cBeta, "HSMC") + "\n"
               "unset multiplot\n", {"compare", "compare_hsmc", "compare_dist", "compare_dist_hsmc"}});
  f.push_back({"torques.png", "Wheel torques",
               "set multiplot layout 2,2 title 'Wheel torques'\n" + TorquePanels("balance") + TorquePanels("track") +
                   "unset multiplot\n",
               {"balance", "track"}});
  if (!history_file.empty()) {
    f.push_back({"convergence.png", "Tuning convergence",
                 "set datafile separator ','\nset logscale y\nset xlabel 'evaluation'\nset ylabel 'best cost so far'\n"
                 "set title 'Tuning convergence, stage by stage'\n" + StageMarks(history_file) +
                     "plot 'history.csv' using 1:5 every ::1 with lines lw 2 title 'best so far (resets at each stage)'\n"
                     "unset logscale y\nunset arrow\nunset label\n",
                 {}});
  }
  return f;
}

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

// One scenario's row of a robustness summary.csv.
struct RobotRow {
  std::string scenario;
  double samples, falls, settle_p5, settle_p50, settle_p95, peak_p50, late_p50, late_max, saturation_p95;
};

std::vector<RobotRow> ReadRobotSummary(const std::string& path) {
  const std::array<const char*, 10> columns = {"scenario",        "samples",         "falls",
                                               "settle_all_p5",   "settle_all_p50",  "settle_all_p95",
                                               "peak_torque_p50", "chatter_u1_late_p50", "chatter_u1_late_max",
                                               "saturation_p95"};
  std::vector<RobotRow> rows;
  for (const CsvRow<10>& r : ReadCsvColumns(path, columns)) {
    double v[9];
    for (int i = 1; i < 10; ++i) v[i - 1] = CsvNumber(r.cells[i], path, r.line, columns[i]);
    rows.push_back({r.cells[0], v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]});
  }
  return rows;
}

// Gain sets on one robot's Monte-Carlo (`twbmr robustness` of each, left in
// on_robot/ beside the report by scripts/main.sh): this set, the robot's
// set tuned for an ideal actuator, and the robot's set tuned with its motor.
std::string OnARobot(const std::string& dir) {
  const std::pair<const char*, const char*> sets[] = {
      {"paper", "paper_set"}, {"robot, ideal actuator", "ideal_actuator_set"}, {"robot, with its motor", "robot_set"}};
  std::vector<std::pair<std::string, std::string>> found;
  for (const auto& [name, folder] : sets) {
    const std::string file = dir + "/on_robot/" + folder + "/summary.csv";
    if (std::filesystem::exists(file)) found.emplace_back(name, file);
  }
  if (found.size() < 2) return "";
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## On a robot\n\nThis set and the sets tuned for the robot of `configs/robot.yaml` "
                    "(`on_robot/` holds one folder a set), each run on the same fresh plant samples of that robot's "
                    "uncertainty, with its sensors, delay, alpha bias, torque limit and motor lag, where it has one "
                    "(`twbmr robustness`, `on_robot/*/samples.csv`). Quantiles are over the samples that "
                    "stayed up; the torque rate is u1's over each run's second half (`chatter_u1_late`), saturation "
                    "the fraction of samples at the torque limit.\n\n"
                    "| scenario | set | falls | settle_all 5 / 50 / 95 % (s) | peak torque, median (N m) | "
                    "steady torque rate, median / max (N m/s) | saturation, 95 % |\n"
                    "|---|---|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, file] : found) {
    for (const RobotRow& r : ReadRobotSummary(file)) {
      fmt::format_to(o, "| {} | {} | {}/{} | {:.3f} / {:.3f} / {:.3f} | {:.1f} | {:.4g} / {:.4g} | {:.3g} |\n", r.scenario,
                     name, r.falls, r.samples, r.settle_p5, r.settle_p50, r.settle_p95, r.peak_p50, r.late_p50, r.late_max,
                     r.saturation_p95);
    }
  }
  fmt::format_to(o, "\nThe robot's reports: `on_robot/*/report.md`.\n\n");
  return fmt::to_string(out);
}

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

}  // namespace

std::string WriteReport(const Job& job, const Gains& gains, const ReportOptions& options) {
  namespace fs = std::filesystem;
  const std::string data = options.out_dir + "/data";
  MakeDirectories(data, "report");
  std::vector<RunMetrics> metrics;
  for (const Scenario& sc : job.scenarios) {
    RunSummary summary;
    const std::vector<Sample> rows = RecordRun(job.plant, gains, sc, &summary);
    WriteFileAtomically(data + "/" + FileStem(sc.name) + ".csv", FormatRunCsv(rows));
    metrics.push_back(MetricsOfRows(rows, sc, summary));
  }
  const bool have_history = !options.history_file.empty() && fs::exists(options.history_file);
  if (have_history && fs::path(options.history_file) != fs::path(options.out_dir + "/history.csv")) {
    CopyFileAtomically(options.history_file, options.out_dir + "/history.csv");
  }
  std::vector<Figure> figures;
  for (const Figure& f : PaperFigures(job, have_history ? options.out_dir + "/history.csv" : "")) {
    const bool all = std::all_of(f.needs.begin(), f.needs.end(), [&](const std::string& n) { return job.FindScenario(n); });
    if (all) figures.push_back(f);
  }
  // Every scenario is drawn: those no figure of the paper's draws get one of their own.
  for (const Scenario& sc : job.scenarios) {
    const bool drawn = std::any_of(figures.begin(), figures.end(), [&](const Figure& f) {
      return std::find(f.needs.begin(), f.needs.end(), sc.name) != f.needs.end();
    });
    if (!drawn) figures.push_back({"scenario_" + FileStem(sc.name) + ".png", "Scenario " + sc.name, ScenarioFigure(sc.name), {sc.name}});
  }
  std::string script = GnuplotPreamble();
  for (const Figure& f : figures) script += GnuplotOutput(f.file) + "set xlabel 't (s)'\nunset title\n" + f.script;
  std::vector<std::string> missing;
  const std::string failed = RunGnuplot(options.out_dir, script);
  if (!failed.empty()) {
    for (const Figure& f : figures) missing.push_back(f.file);
  }

  fmt::memory_buffer md;
  auto o = std::back_inserter(md);
  fmt::format_to(o, "# twbmr report: {}\n\nJob `{}`; gains `{}`.\n\n", job.file, job.file,
                 options.gains_file.empty() ? "(the job's)" : options.gains_file);
  fmt::format_to(o, "```yaml\ngains: {}\n```\n\n", FormatGainsFlow(gains));
  if (HasThePapersCases(job)) {
    fmt::format_to(o, "## The paper's claims\n\n{}{}\n", Verdicts(job, gains, metrics),
                   BalanceLimit(job, metrics, options.out_dir));
  }
  std::vector<std::string> titles;
  for (const Scenario& sc : job.scenarios) titles.push_back(sc.name);
  fmt::format_to(o, "## Metrics per scenario\n\nSettling: last time outside the band; integrals over the whole run; "
                    "torques in N m.\n\n{}\n", FormatMetricsTable(titles, metrics, TableStyle::kMarkdown));
  fmt::format_to(o, "{}", OnARobot(options.out_dir));
  fmt::format_to(o, "{}", FrontsSection(options.out_dir));
  fmt::format_to(o, "## Figures\n\n");
  if (!missing.empty()) {
    fmt::format_to(o, "These figures are missing ({}): {}. With gnuplot installed (`apt-get install gnuplot-nox`), "
                      "run `gnuplot figures.gp` in this folder; the data is in `data/`.\n\n",
                   failed, fmt::join(missing, ", "));
  }
  for (const Figure& f : figures) fmt::format_to(o, "### {}\n\n![{}]({})\n\n", f.title, f.title, f.file);
  // Figures other commands left in this folder (scripts/paper.sh runs them first).
  const std::pair<const char*, const char*> extras[] = {
      {"pareto/sweep.png", "Settling time against the overshoot bound (twbmr sweep, pareto/sweep.csv)"},
      {"torque_limit/sweep.png", "Settling time against the per-wheel torque limit (twbmr sweep, torque_limit/sweep.csv)"},
      {"poles/tilt.png", "Linear designs against the initial tilt (twbmr poles --tilts, poles/tilt.csv)"},
      {"identify/fit.png", "Identification fit (twbmr identify, identify/report.md)"}};
  for (const auto& [file, title] : extras) {
    if (fs::exists(options.out_dir + "/" + file)) fmt::format_to(o, "### {}\n\n![{}]({})\n\n", title, title, file);
  }
  WriteFileAtomically(options.out_dir + "/report.md", fmt::to_string(md));
  return failed;
}

}  // namespace twbmr
