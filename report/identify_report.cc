#include "report/identify_report.h"

#include <iterator>

#include <fmt/format.h>

#include "io/atomic_file.h"
#include "report/gnuplot.h"
#include "identify/identify_result.h"
#include "objectives/identify_residuals.h"

namespace twbmr {
namespace {

std::string FitCsv(const LogData& log, const std::vector<Eigen::Vector4d>& fit, const std::vector<Eigen::Vector4d>& nominal) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "t");
  for (const char* kind : {"logged", "identified", "nominal"}) {
    for (const char* c : kShootingNames) fmt::format_to(o, ",{}_{}", c, kind);
  }
  fmt::format_to(o, "\n");
  for (int k = 0; k < log.size(); ++k) {
    fmt::format_to(o, "{}", log.t[k]);
    for (int c = 0; c < kShootSize; ++c) fmt::format_to(o, ",{}", LoggedShootingChannel(log, c, k));
    for (int c = 0; c < kShootSize; ++c) fmt::format_to(o, ",{}", fit[k][c]);
    for (int c = 0; c < kShootSize; ++c) fmt::format_to(o, ",{}", nominal[k][c]);
    fmt::format_to(o, "\n");
  }
  return fmt::to_string(out);
}

std::string FitScript(double t_max) {
  const char* units[kShootSize] = {"v (m/s)", "alpha (rad)", "alpha_dot (rad/s)", "beta_dot (rad/s)"};
  std::string s = GnuplotPreamble() + "set output twbmr_figures.'fit.png'\n";
  s += fmt::format("set xrange [0:{}]\n", t_max);
  s += "set multiplot layout 2,2 title 'Logged signals against open-loop re-simulation (segments from the logged state)'\n";
  for (int c = 0; c < kShootSize; ++c) {
    s += fmt::format("set ylabel '{}'\nplot 'data/fit.csv' using 1:{} with points pt 7 ps 0.2 lc rgb 'gray50' title 'logged', "
                     "'' using 1:{} with lines lw 2 title 'identified plant', '' using 1:{} with lines lw 1 dt 2 title 'nominal plant'\n",
                     units[c], 2 + c, 2 + kShootSize + c, 2 + 2 * kShootSize + c);
  }
  return s + "unset multiplot\n";
}

}  // namespace

bool WriteIdentifyReport(const std::string& out_dir, const std::string& job_file, const PlantParams& nominal,
                         const IdentifySpec& spec, const LogData& raw, const IdentifyResult& result) {
  MakeDirectories(out_dir + "/data", "report");
  const double segment = 0.25;  // long enough to see the plant's instability act
  // The log as the fit saw it, at the identified latency.
  const LogData log = AlignReadings(raw, result.delay, result.delay_profiled ? spec.latency_max : 0);
  IdentifyResult as_nominal = result;
  as_nominal.plant = nominal;
  WriteFileAtomically(out_dir + "/data/fit.csv", FitCsv(log, ResimulateInSegments(result, log, segment),
                                                        ResimulateInSegments(as_nominal, log, segment)));
  // The first seconds: enough to see each segment's drift.
  const double t_max = std::min(log.t.back(), log.t.front() + 4.0);
  const std::string failed = RunGnuplot(out_dir, FitScript(t_max));
  const bool drawn = failed.empty();

  fmt::memory_buffer md;
  auto o = std::back_inserter(md);
  fmt::format_to(o, "# twbmr identification report\n\nJob `{}`, log `{}` ({} samples, median Ts = {:.6g} s), method {}.\n\n", job_file,
                 log.file, raw.size(), log.Ts,
                 spec.method == IdentifyMethod::kEquationError ? "equation error" : "multiple shooting");
  fmt::format_to(o, "## Estimates\n\n{}\n", FormatEstimatesTable(result));
  fmt::format_to(o, "Fit: {} iterations, {}; cost {:.6g} -> {:.6g}; condition (relative units) {:.3g}; covariance by {}, "
                    "standard deviations scaled by {:.3g} (reduced chi-square and residual correlation).\n\n",
                 result.iterations, result.termination, result.initial_cost, result.final_cost, result.condition,
                 result.covariance, result.std_scale);
  if (!result.warnings.empty()) {
    fmt::format_to(o, "Warnings:\n\n");
    for (const std::string& w : result.warnings) fmt::format_to(o, "- {}\n", w);
    fmt::format_to(o, "\n");
  }
  fmt::format_to(o, "## Fit\n\nEach {} s segment of the log is re-simulated open loop from its logged state with the logged "
                    "torques (through the identified lag), once with the identified plant and once with the nominal one.\n\n", segment);
  if (drawn) {
    fmt::format_to(o, "![Logged against re-simulated signals](fit.png)\n");
  } else {
    fmt::format_to(o, "fit.png is missing ({}): with gnuplot installed (`apt-get install gnuplot-nox`), "
                      "run `gnuplot figures.gp` here; the data is in `data/fit.csv`.\n", failed);
  }
  WriteFileAtomically(out_dir + "/report.md", fmt::to_string(md));
  return drawn;
}

}  // namespace twbmr
