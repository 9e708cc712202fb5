#include "report/report.h"

#include <algorithm>
#include <tuple>
#include <filesystem>
#include <iterator>

#include <fmt/format.h>

#include "core/sliding_linearisation.h"
#include "objectives/metrics.h"
#include "io/atomic_file.h"
#include "report/gnuplot.h"
#include "base/input_error.h"
#include "io/gain_file.h"
#include "io/run_csv.h"

namespace twbmr {
namespace {

struct Figure {
  std::string file, title, script;  // script: gnuplot commands after `set output`
  std::vector<std::string> needs;   // scenarios it plots
};

std::string Csv(const std::string& scenario) { return "'data/" + scenario + ".csv'"; }

// Column numbers of the run CSV (1-based for gnuplot).
enum Col { cT = 1, cX, cY, cBeta, cAlpha, cV, cAlphaDot, cBetaDot, cU1, cU2, cTL, cTR, cEx, cEy, cEbeta, cXd, cYd };

std::string Line(const std::string& sc, int col, const std::string& title) {
  return fmt::format("{} using {}:{} with lines lw 2 title '{}'", Csv(sc), static_cast<int>(cT), col, title);
}

std::vector<Figure> PaperFigures(bool have_history) {
  std::vector<Figure> f;
  f.push_back({"fig3_balance.png", "Fig. 3: balancing from alpha(0) = 1 rad",
               "set multiplot layout 2,1 title 'Balancing from alpha(0) = 1 rad'\n"
               "set ylabel 'position error (m)'\nplot " + Line("balance", cEx, "e_x") + ", " + Line("balance", cEy, "e_y") + "\n"
               "set ylabel 'v (m/s), alpha (rad)'\nplot " + Line("balance", cV, "v (m/s)") + ", " + Line("balance", cAlpha, "alpha (rad)") + "\n"
               "unset multiplot\n", {"balance"}});
  f.push_back({"fig4_track.png", "Fig. 4: tracking a 1 m/s line from (-1, -1)",
               "set multiplot layout 2,2 title 'Tracking a 1 m/s line from (-1, -1)'\n"
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset title 'path'\nplot " + Csv("track") + " using 2:3 with lines lw 2 title 'robot', " +
                   Csv("track") + " using 16:17 with lines lw 2 dt 2 title 'reference'\n"
               "set xlabel 't (s)'\nset ylabel 'error (m, rad)'\nset title 'errors'\nplot " + Line("track", cEx, "e_x (m)") + ", " + Line("track", cEy, "e_y (m)") + ", " + Line("track", cEbeta, "e_beta (rad)") + "\n"
               "set ylabel 'v (m/s)'\nset title 'speed'\nplot " + Line("track", cV, "v") + "\n"
               "set ylabel 'alpha (rad)'\nset title 'tilt'\nplot " + Line("track", cAlpha, "alpha") + "\n"
               "unset multiplot\n", {"track"}});
  for (const auto& [file, title, sc] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"fig5_disturbance.png", "Fig. 5: tracking under d = sin(40 t)", "robust_dist"},
           {"fig6_payload.png", "Fig. 6: d = sin(40 t) and m_p = 33 kg", "robust_payload"}}) {
    f.push_back({file, title,
                 "set multiplot layout 2,1 title '" + title + "'\n"
                 "set ylabel 'alpha (rad)'\nplot " + Line(sc, cAlpha, "alpha, " + sc) + ", " + Line("track", cAlpha, "alpha, nominal") + "\n"
                 "set ylabel 'beta (rad)'\nplot " + Line(sc, cBeta, "beta, " + sc) + ", " + Line("track", cBeta, "beta, nominal") + "\n"
                 "unset multiplot\n", {sc, "track"}});
  }
  f.push_back({"fig7_compare.png", "Fig. 7: FTSMC against HSMC with the same gains",
               "set multiplot layout 2,2 title 'FTSMC against HSMC, alpha(0) = 1 rad, beta(0) = pi/6'\n"
               "set ylabel 'alpha (rad)'\nset title 'no disturbance'\nplot " + Line("compare", cAlpha, "FTSMC") + ", " + Line("compare_hsmc", cAlpha, "HSMC") + "\n"
               "set title 'd = 0.5 sin(20 t)'\nplot " + Line("compare_dist", cAlpha, "FTSMC") + ", " + Line("compare_dist_hsmc", cAlpha, "HSMC") + "\n"
               "set ylabel 'beta (rad)'\nset title 'no disturbance'\nplot " + Line("compare", cBeta, "FTSMC") + ", " + Line("compare_hsmc", cBeta, "HSMC") + "\n"
               "set title 'd = 0.5 sin(20 t)'\nplot " + Line("compare_dist", cBeta, "FTSMC") + ", " + Line("compare_dist_hsmc", cBeta, "HSMC") + "\n"
               "unset multiplot\n", {"compare", "compare_hsmc", "compare_dist", "compare_dist_hsmc"}});
  f.push_back({"torques.png", "Wheel torques",
               "set multiplot layout 2,1 title 'Wheel torques'\n"
               "set ylabel 'torque (N m)'\nset title 'balance'\nplot " + Line("balance", cTL, "T_L") + ", " + Line("balance", cTR, "T_R") + "\n"
               "set title 'track'\nplot " + Line("track", cTL, "T_L") + ", " + Line("track", cTR, "T_R") + "\n"
               "unset multiplot\n", {"balance", "track"}});
  if (have_history) {
    f.push_back({"convergence.png", "Tuning convergence",
                 "set datafile separator ','\nset logscale y\nset xlabel 'evaluation'\nset ylabel 'best cost so far'\n"
                 "set title 'Tuning convergence, stage by stage'\n"
                 "plot 'history.csv' using 1:5 every ::1 with lines lw 2 title 'best so far (resets at each stage)'\n"
                 "unset logscale y\n", {}});
  }
  return f;
}

std::string MetricsTable(const Job& job, const std::vector<RunMetrics>& metrics) {
  const char* rows[] = {"settle_all", "settle_e_x", "settle_v", "settle_alpha", "settle_e_beta", "overshoot_alpha",
                        "max_abs_alpha", "iae_alpha", "itae_alpha", "effort", "peak_torque", "chatter_u1", "chatter_u2"};
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "| scenario | outcome |");
  for (const char* r : rows) fmt::format_to(o, " {} |", r);
  fmt::format_to(o, "\n|---|---|");
  for (std::size_t i = 0; i < std::size(rows); ++i) fmt::format_to(o, "---|");
  fmt::format_to(o, "\n");
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    fmt::format_to(o, "| {} | {} |", job.scenarios[i].name, OutcomeName(metrics[i].outcome));
    for (const char* r : rows) fmt::format_to(o, " {:.4g} |", MetricByName(metrics[i], r));
    fmt::format_to(o, "\n");
  }
  return fmt::to_string(out);
}

const RunMetrics* Find(const Job& job, const std::vector<RunMetrics>& m, const std::string& name) {
  for (std::size_t i = 0; i < job.scenarios.size(); ++i) {
    if (job.scenarios[i].name == name) return &m[i];
  }
  return nullptr;
}

std::string Verdicts(const Job& job, const Gains& g, const std::vector<RunMetrics>& m) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "| claim (paper) | paper | twbmr | met |\n|---|---|---|---|\n");
  if (const RunMetrics* b = Find(job, m, "balance")) {
    const double settle = std::max({b->signal[kSigEx].settle, b->signal[kSigV].settle, b->signal[kSigAlpha].settle});
    fmt::format_to(o, "| balance: x, v, alpha in their bands by | about 3 s | {:.3f} s | {} |\n", settle, settle <= 3 ? "yes" : "no");
    fmt::format_to(o, "| balance: alpha overshoot | about 0.4 rad | {:.3f} rad | {} |\n", b->overshoot_alpha,
                   b->overshoot_alpha <= 0.4 ? "yes" : "no");
  }
  if (const RunMetrics* t = Find(job, m, "track")) {
    const double settle = std::max(t->signal[kSigEx].settle, t->signal[kSigEy].settle);
    fmt::format_to(o, "| track: e_x, e_y in 0.05 m by | about 3 s | {:.3f} s | {} |\n", settle, settle <= 3 ? "yes" : "no");
  }
  for (const char* sc : {"robust_dist", "robust_payload"}) {
    if (const RunMetrics* r = Find(job, m, sc)) {
      fmt::format_to(o, "| {}: stays up, settles by 4 s | stable | {}, {:.3f} s | {} |\n", sc, OutcomeName(r->outcome),
                     r->settle_all, !r->failed() && r->settle_all <= 4 ? "yes" : "no");
    }
  }
  const RunMetrics* f = Find(job, m, "compare");
  const RunMetrics* h = Find(job, m, "compare_hsmc");
  if (f && h) {
    const bool faster = f->signal[kSigAlpha].settle < h->signal[kSigAlpha].settle;
    const bool less = f->overshoot_alpha < h->overshoot_alpha;
    fmt::format_to(o, "| compare: FTSMC settles alpha faster than HSMC | faster | {:.3f} s vs {:.3f} s | {} |\n",
                   f->signal[kSigAlpha].settle, h->signal[kSigAlpha].settle, faster ? "yes" : "no");
    fmt::format_to(o, "| compare: FTSMC overshoots less than HSMC | less | {:.4f} vs {:.4f} rad | {} |\n",
                   f->overshoot_alpha, h->overshoot_alpha, less ? "yes" : "no");
    if (g.c2 == 0 && g.c4 == 0) fmt::format_to(o, "\nWith c2 = c4 = 0 the two controllers are identical: the comparison confirms nothing.\n");
  }
  if (const RunMetrics* b = Find(job, m, "balance")) {
    const double settle = std::max({b->signal[kSigEx].settle, b->signal[kSigV].settle, b->signal[kSigAlpha].settle});
    if (settle > 3 || b->overshoot_alpha > 0.4) {
      fmt::format_to(o, "\n**Not reproduced: balancing from 1 rad by about 3 s with about 0.4 rad of overshoot.** "
                        "This set settles in {:.2f} s with {:.2f} rad. The limit is the controller's structure at a 1 rad "
                        "start, not the search. On its sliding manifold the balancing loop, linearised upright, is third "
                        "order, s^3 + a2 s^2 + a1 s + a0 with a1 = rho m_p g L / (A - B rho), a0 = kx a1, "
                        "a2 = (c3 A - B rho kx) / (A - B rho), rho = gamma/zeta, A = R a11 + a12, B = R a12 + a22, and "
                        "kx, rho and c3 place its poles anywhere. Linearly that is enough: from a small tilt, with the "
                        "bands and the bound scaled alike, the best placement settles in about 1.8 s with 0.4 times the "
                        "tilt (`twbmr poles --tilts`, the figure \"Linear designs against the initial tilt\" below). "
                        "But the fast placements need rho near A/B, where the denominator of u1 vanishes, and A/B falls "
                        "with the tilt (a12 = m_p L cos(alpha)): {:.2f} upright, {:.2f} at 1 rad. From larger tilts the "
                        "small-tilt optimum overshoots more and more, and from 1 rad it falls; the placements that keep "
                        "0.4 rad from 1 rad settle in 4.7 s at best, and the terminal and integral terms the tuner adds "
                        "move the trade-off only a little (the overshoot sweep below): no set found settles by 3 s with "
                        "less than about 0.6 rad.\n",
                     settle, b->overshoot_alpha, SingularRho(job.plant, 0.0), SingularRho(job.plant, 1.0));
    }
  }
  return fmt::to_string(out);
}

}  // namespace

std::vector<std::string> WriteReport(const Job& job, const Gains& gains, const ReportOptions& options) {
  namespace fs = std::filesystem;
  const std::string data = options.out_dir + "/data";
  MakeDirectories(data, "report");
  std::vector<RunMetrics> metrics;
  for (const Scenario& sc : job.scenarios) {
    RunSummary summary;
    const std::vector<Sample> rows = RecordRun(job.plant, gains, sc, &summary);
    WriteFileAtomically(data + "/" + sc.name + ".csv", FormatRunCsv(rows));
    metrics.push_back(MetricsOfRows(rows, sc, summary));
  }
  const bool have_history = !options.history_file.empty() && fs::exists(options.history_file);
  if (have_history && fs::path(options.history_file) != fs::path(options.out_dir + "/history.csv")) {
    std::error_code ec;  // best effort: the report is written without it
    fs::copy_file(options.history_file, options.out_dir + "/history.csv", fs::copy_options::overwrite_existing, ec);
  }
  std::vector<Figure> figures;
  for (const Figure& f : PaperFigures(have_history)) {
    const bool all = std::all_of(f.needs.begin(), f.needs.end(), [&](const std::string& n) { return job.FindScenario(n); });
    if (all) figures.push_back(f);
  }
  std::string script = GnuplotPreamble();
  for (const Figure& f : figures) script += "set output '" + f.file + "'\nset xlabel 't (s)'\nunset title\n" + f.script;
  std::vector<std::string> missing;
  const bool drawn = RunGnuplot(options.out_dir, script);
  if (!drawn) {
    for (const Figure& f : figures) missing.push_back(f.file);
  }

  fmt::memory_buffer md;
  auto o = std::back_inserter(md);
  fmt::format_to(o, "# twbmr report: {}\n\nJob `{}`; gains `{}`.\n\n", job.file, job.file,
                 options.gains_file.empty() ? "(the job's)" : options.gains_file);
  fmt::format_to(o, "```yaml\ngains: {}\n```\n\n", FormatGainsFlow(gains));
  fmt::format_to(o, "## The paper's claims\n\n{}\n", Verdicts(job, gains, metrics));
  fmt::format_to(o, "## Metrics per scenario\n\nSettling: last time outside the band (0.05 m, 0.05 m/s, 0.02 rad); "
                    "integrals over the whole run; torques in N m.\n\n{}\n", MetricsTable(job, metrics));
  fmt::format_to(o, "## Figures\n\n");
  if (!missing.empty()) {
    fmt::format_to(o, "gnuplot was not found or failed, so these figures are missing: {}. Install it "
                      "(`apt-get install gnuplot-nox`) and run `gnuplot figures.gp` in this folder; the data is in `data/`.\n\n",
                   fmt::join(missing, ", "));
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
  return missing;
}

}  // namespace twbmr
