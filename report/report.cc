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
#include "report/on_robot.h"
#include "report/paper_claims.h"

namespace twbmr {
namespace {

struct Figure {
  std::string file, title, script;  // script: gnuplot commands after `set output`
  std::vector<std::string> needs;   // scenarios it plots
};

std::string Csv(const std::string& scenario) { return GnuplotQuote("data/" + FileStem(scenario) + ".csv"); }

// The run CSV's column of that name (io/run_csv.h), 1-based for gnuplot.
constexpr int Col(std::string_view name) {
  for (int i = 0; i < kRunCsvColumns; ++i) {
    if (name == kRunCsvNames[i]) return i + 1;
  }
  return 0;
}

std::string Line(const std::string& sc, int col, const std::string& title) {
  return fmt::format("{} using {}:{} with lines lw 2 title {}", Csv(sc), Col("t"), col, GnuplotQuote(title));
}

// Torques chatter: thin lines, so that the band they fill reads as a band.
std::string ThinLine(const std::string& sc, int col, const std::string& title) {
  return fmt::format("{} using {}:{} with lines lw 0.5 title {}", Csv(sc), Col("t"), col, GnuplotQuote(title));
}

// The wheel torques of a scenario: the whole run, and its first half second
// where the reaching phase is.
std::string TorquePanels(const std::string& sc) {
  const std::string both = ThinLine(sc, Col("T_L"), "T_L") + ", " + ThinLine(sc, Col("T_R"), "T_R");
  return "set ylabel 'torque (N m)'\nset title " + GnuplotQuote(sc) + "\nplot " + both + "\n" +
         "set title " + GnuplotQuote(sc + ", first 0.5 s") + "\nset xrange [0:0.5]\nplot " + both + "\nset xrange [*:*]\n";
}

// A scenario no figure of the paper's draws: its errors, tilt and speed,
// and torques, under its own name.
std::string ScenarioFigure(const std::string& sc) {
  return "set multiplot layout 3,1 title " + GnuplotQuote("Scenario " + sc) + "\n" +
         "set ylabel 'error (m, rad)'\nplot " + Line(sc, Col("e_x"), "e_x (m)") + ", " + Line(sc, Col("e_y"), "e_y (m)") + ", " +
         Line(sc, Col("e_beta"), "e_beta (rad)") + "\n"
         "set ylabel 'v (m/s), alpha (rad)'\nplot " + Line(sc, Col("v"), "v (m/s)") + ", " + Line(sc, Col("alpha"), "alpha (rad)") + "\n"
         "set ylabel 'torque (N m)'\nplot " + ThinLine(sc, Col("T_L"), "T_L") + ", " + ThinLine(sc, Col("T_R"), "T_R") + "\n"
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
               "set ylabel 'position error (m)'\nplot " + Line("balance", Col("e_x"), "e_x") + ", " + Line("balance", Col("e_y"), "e_y") + "\n"
               "set ylabel 'v (m/s), alpha (rad)'\nplot " + Line("balance", Col("v"), "v (m/s)") + ", " + Line("balance", Col("alpha"), "alpha (rad)") + "\n"
               "unset multiplot\n", {"balance"}});
  f.push_back({"fig4_track.png", "Fig. 4: " + track,
               "set multiplot layout 2,2 title " + GnuplotQuote(track) + "\n"
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset title 'path'\nplot " + Csv("track") + " using 2:3 with lines lw 2 title 'robot', " +
                   Csv("track") + " using 16:17 with lines lw 2 dt 2 title 'reference'\n"
               "set xlabel 't (s)'\nset ylabel 'error (m, rad)'\nset title 'errors'\nplot " + Line("track", Col("e_x"), "e_x (m)") + ", " + Line("track", Col("e_y"), "e_y (m)") + ", " + Line("track", Col("e_beta"), "e_beta (rad)") + "\n"
               "set ylabel 'v (m/s)'\nset title 'speed'\nplot " + Line("track", Col("v"), "v") + "\n"
               "set ylabel 'alpha (rad)'\nset title 'tilt'\nplot " + Line("track", Col("alpha"), "alpha") + "\n"
               "unset multiplot\n", {"track"}});
  for (const auto& [file, title, sc] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"fig5_disturbance.png", "Fig. 5: tracking under " + DisturbanceTitle(job, "robust_dist"), "robust_dist"},
           {"fig6_payload.png", "Fig. 6: " + DisturbanceTitle(job, "robust_payload") + " and " + PayloadTitle(job, "robust_payload"),
            "robust_payload"}}) {
    f.push_back({file, title,
                 "set multiplot layout 2,1 title " + GnuplotQuote(title) + "\n"
                 "set ylabel 'alpha (rad)'\nplot " + Line(sc, Col("alpha"), "alpha, " + sc) + ", " + Line("track", Col("alpha"), "alpha, nominal") + "\n"
                 "set ylabel 'beta (rad)'\nplot " + Line(sc, Col("beta"), "beta, " + sc) + ", " + Line("track", Col("beta"), "beta, nominal") + "\n"
                 "unset multiplot\n", {sc, "track"}});
  }
  f.push_back({"fig7_compare.png", "Fig. 7: FTSMC against HSMC with the same gains",
               "set multiplot layout 2,2 title " + GnuplotQuote(CompareTitle(job)) + "\n"
               "set ylabel 'alpha (rad)'\nset title " + GnuplotQuote(DisturbanceTitle(job, "compare")) + "\nplot " + Line("compare", Col("alpha"), "FTSMC") + ", " + Line("compare_hsmc", Col("alpha"), "HSMC") + "\n"
               "set title " + GnuplotQuote(DisturbanceTitle(job, "compare_dist")) + "\nplot " + Line("compare_dist", Col("alpha"), "FTSMC") + ", " + Line("compare_dist_hsmc", Col("alpha"), "HSMC") + "\n"
               "set ylabel 'beta (rad)'\nset title " + GnuplotQuote(DisturbanceTitle(job, "compare")) + "\nplot " + Line("compare", Col("beta"), "FTSMC") + ", " + Line("compare_hsmc", Col("beta"), "HSMC") + "\n"
               "set title " + GnuplotQuote(DisturbanceTitle(job, "compare_dist")) + "\nplot " + Line("compare_dist", Col("beta"), "FTSMC") + ", " + Line("compare_dist_hsmc", Col("beta"), "HSMC") + "\n"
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
  if (options.claims) {
    fmt::format_to(o, "## The claims of `{}`\n\n{}{}\n", options.claims->file, Verdicts(*options.claims, job, gains, metrics),
                   LimitAnalysis(*options.claims, job, metrics, options.out_dir));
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
