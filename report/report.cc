#include "report/report.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/atomic_file.h"
#include "io/gain_file.h"
#include "io/run_csv.h"
#include "objectives/metrics.h"
#include "report/figures.h"
#include "report/fronts.h"
#include "report/gnuplot.h"
#include "report/search_section.h"
#include "report/metrics_table.h"
#include "report/on_robot.h"
#include "report/paper_claims.h"
#include "verify/tune_checks.h"

namespace twbmr {

namespace {

// The last tuning stage's requirements as the set meets them on the
// nominal plant, and its free parameters at a bound, as `tune` prints them.
std::string ChecksSection(const Job& job, const Gains& gains, const std::vector<std::string>& names,
                          const std::vector<RunMetrics>& metrics) {
  if (!job.tuning || job.tuning->stages.empty()) return "";
  const std::vector<RequirementCheck> requirements = CheckRequirements(job.tuning->stages.back().cost, names, metrics);
  const std::vector<BoundCheck> bounds =
      ParametersAtBounds(*job.tuning, GainSet{gains, job.controller.boundary_layer, job.controller.eps, job.controller.lowpass});
  if (requirements.empty() && bounds.empty()) return "";
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## Requirements and bounds\n\n");
  if (!requirements.empty()) {
    fmt::format_to(o, "The last tuning stage's requirements, this set on the nominal plant (its robust samples are in "
                      "`robustness`'s report):\n\n| scenario | metric | value | bound | |\n|---|---|---:|---:|---|\n");
    for (const RequirementCheck& r : requirements) {
      fmt::format_to(o, "| {} | {} | {:.6g} | <= {:.6g} | {} |\n", r.scenario, r.metric, r.value, r.max, r.met ? "met" : "**NOT met**");
    }
    fmt::format_to(o, "\n");
  }
  fmt::format_to(o, "{}", bounds.empty() ? "No free parameter ended within 0.1 % of its range of a bound.\n\n"
                                         : "Free parameters within 0.1 % of their range of a bound (the search pushes "
                                           "against them):\n\n| parameter | value | bound | stage |\n|---|---:|---|---|\n");
  for (const BoundCheck& b : bounds) {
    fmt::format_to(o, "| {} | {:.8g} | {} {:.8g} | {} |\n", b.parameter, b.value, b.upper ? "upper" : "lower", b.bound, b.stage);
  }
  if (!bounds.empty()) fmt::format_to(o, "\n");
  return fmt::to_string(out);
}

}  // namespace

std::string WriteReport(const Job& job, const Gains& gains, const std::vector<RecordedRun>& runs,
                        const ReportOptions& options) {
  namespace fs = std::filesystem;
  // A figures file that names what the job lacks fails before anything is written.
  std::vector<Figure> figures;
  if (options.figures) figures = FiguresOf(*options.figures, job);
  const std::string data = options.out_dir + "/data";
  MakeDirectories(data, "report");
  if (runs.size() != job.scenarios.size()) throw std::logic_error("WriteReport: one run per scenario of the job");
  std::vector<RunMetrics> metrics;
  for (const RecordedRun& run : runs) {
    WriteFileAtomically(data + "/" + FileStem(run.scenario) + ".csv", FormatRunCsv(run.rows));
    metrics.push_back(run.metrics);
  }
  const bool have_history = !options.history_file.empty() && fs::exists(options.history_file);
  if (have_history && fs::path(options.history_file) != fs::path(options.out_dir + "/history.csv")) {
    CopyFileAtomically(options.history_file, options.out_dir + "/history.csv");
  }
  if (have_history) figures.push_back(ConvergenceFigure(options.out_dir + "/history.csv"));
  // Every scenario is drawn: those no other figure draws get one of their own.
  for (const Scenario& sc : job.scenarios) {
    const bool drawn = std::any_of(figures.begin(), figures.end(), [&](const Figure& f) {
      return std::find(f.needs.begin(), f.needs.end(), sc.name) != f.needs.end();
    });
    if (!drawn) figures.push_back(ScenarioFigure(sc.name));
  }
  std::vector<std::string> scripts;
  for (const Figure& f : figures) scripts.push_back(GnuplotOutput(f.file) + "set xlabel 't (s)'\nunset title\n" + f.script);
  const std::vector<Front> fronts = FindFronts(options.out_dir);
  if (const std::string s = FrontsScript(fronts); !s.empty()) scripts.push_back(GnuplotOutput("fronts.png") + s);
  std::vector<std::string> missing;
  const std::string failed = RunGnuplot(options.out_dir, GnuplotPreamble(), scripts, options.processes);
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
  fmt::format_to(o, "{}", ChecksSection(job, gains, titles, metrics));
  fmt::format_to(o, "{}", OnARobot(options.out_dir));
  fmt::format_to(o, "{}", SearchSection(options.out_dir));
  fmt::format_to(o, "{}", FrontsSection(fronts, failed));
  fmt::format_to(o, "## Figures\n\n");
  if (!missing.empty()) {
    fmt::format_to(o, "These figures are missing ({}): {}. With gnuplot installed (`apt-get install gnuplot-nox`), "
                      "run `gnuplot figures.gp` in this folder; the data is in `data/`.\n\n",
                   failed, fmt::join(missing, ", "));
  }
  for (const Figure& f : figures) fmt::format_to(o, "### {}\n\n![{}]({})\n\n", f.heading, f.heading, f.file);
  // Pictures other commands drew into this folder.
  if (options.figures) {
    for (const Picture& p : options.figures->pictures) {
      if (fs::exists(options.out_dir + "/" + p.file)) fmt::format_to(o, "### {}\n\n![{}]({})\n\n", p.heading, p.heading, p.file);
    }
  }
  WriteFileAtomically(options.out_dir + "/report.md", fmt::to_string(md));
  return failed;
}

}  // namespace twbmr
