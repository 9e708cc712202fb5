#include "report/robustness_report.h"

#include "verify/verdicts.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "base/interrupt.h"
#include "batch/batch_evaluator.h"
#include "batch/processes.h"
#include "batch/run_codec.h"
#include "io/atomic_file.h"
#include "base/statistics.h"
#include "report/gnuplot.h"
#include "report/spectrum.h"

namespace twbmr {
namespace {

constexpr std::array<double, 3> kSpread = {0.05, 0.5, 0.95};


// The metrics the summary quotes, beside those the requirements name.
std::vector<std::string> QuotedMetrics(const CostSpec& criteria) {
  std::vector<std::string> names = QuotedMetricNames();
  for (const Requirement& q : criteria.requirements) {
    if (std::find(names.begin(), names.end(), q.metric) == names.end()) names.push_back(q.metric);
  }
  return names;
}

std::string SamplesCsv(const std::vector<ScenarioRobustness>& results, const std::vector<int>& params) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "sample,scenario");
  for (int p : params) fmt::format_to(o, ",{}", RobotParamName(p));
  fmt::format_to(o, ",sensors.delay,noise_seed,outcome");
  for (const std::string& m : MetricNames()) fmt::format_to(o, ",{}", m);
  fmt::format_to(o, "\n");
  for (const ScenarioRobustness& r : results) {
    for (const SampleRun& s : r.runs) {
      fmt::format_to(o, "{},{}", s.sample, r.scenario);
      for (int p : params) {
        const auto at = std::find_if(s.drawn.rbegin(), s.drawn.rend(), [&](const auto& d) { return d.first == p; });
        fmt::format_to(o, ",{}", at->second);
      }
      fmt::format_to(o, ",{},{},{}", s.delay, s.noise_seed, OutcomeName(s.metrics.outcome));
      for (const std::string& m : MetricNames()) fmt::format_to(o, ",{}", ReportedMetric(s.metrics, m));
      fmt::format_to(o, "\n");
    }
  }
  return fmt::to_string(out);
}

// t, the nominal run, and the 5, 50 and 95 % quantiles over the samples
// still up at t, for alpha and e_x.
std::string EnvelopeCsv(const ScenarioRobustness& r) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "t,alpha_nominal,alpha_p5,alpha_p50,alpha_p95,e_x_nominal,e_x_p5,e_x_p50,e_x_p95\n");
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (i % 256 == 0) ThrowIfInterrupted();  // thousands of rows of thousands of samples
    std::vector<double> alpha, e_x;
    for (const SampleRun& s : r.runs) {
      if (i < s.alpha.size()) alpha.push_back(s.alpha[i]), e_x.push_back(s.e_x[i]);
    }
    const auto a = Quantiles(std::move(alpha), kSpread), e = Quantiles(std::move(e_x), kSpread);
    fmt::format_to(o, "{},{},{},{},{},{},{},{},{}\n", r.t[i], r.nominal_alpha[i], a[0], a[1], a[2], r.nominal_e_x[i],
                   e[0], e[1], e[2]);
  }
  return fmt::to_string(out);
}

// One row per scenario: what other reports quote (the paper report's "On a robot").
std::string SummaryCsv(const std::vector<ScenarioRobustness>& results) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "scenario,samples,falls,settle_all_p5,settle_all_p50,settle_all_p95,peak_torque_p50,peak_torque_p95,"
                    "chatter_u1_p50,chatter_u1_late_p50,chatter_u1_late_p95,chatter_u1_late_max,saturation_p50,"
                    "saturation_p95,chatter_u2_late_p50,chatter_u2_late_max\n");
  for (const ScenarioRobustness& r : results) {
    std::vector<double> settle, peak, chatter, late, saturation, late_u2;
    int falls = 0;
    for (const SampleRun& s : r.runs) {
      if (Failed(s.metrics.outcome)) {
        ++falls;
        continue;
      }
      settle.push_back(ReportedMetric(s.metrics, "settle_all"));
      peak.push_back(s.metrics.peak_torque);
      chatter.push_back(s.metrics.chatter_u1);
      late.push_back(s.metrics.chatter_u1_late);
      late_u2.push_back(s.metrics.chatter_u2_late);
      saturation.push_back(s.metrics.saturation);
    }
    const auto t = Quantiles(std::move(settle), kSpread);
    const auto p = Quantiles(std::move(peak), std::array<double, 2>{0.5, 0.95});
    const auto c = Quantiles(std::move(chatter), std::array<double, 1>{0.5});
    const auto l = Quantiles(std::move(late), std::array<double, 3>{0.5, 0.95, 1.0});
    const auto q = Quantiles(std::move(saturation), std::array<double, 2>{0.5, 0.95});
    const auto l2 = Quantiles(std::move(late_u2), std::array<double, 2>{0.5, 1.0});
    fmt::format_to(o, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.scenario, r.runs.size(), falls, t[0], t[1], t[2],
                   p[0], p[1], c[0], l[0], l[1], l[2], q[0], q[1], l2[0], l2[1]);
  }
  return fmt::to_string(out);
}

// The nominal run's commanded torques over its second half (the steady
// state: t, u1, T_L, T_R) and the amplitude spectrum of u1 there.
struct SteadyTorques {
  std::string csv, spectrum_csv;
  double peak_frequency = 0, peak_amplitude = 0;  // the largest line above 0 Hz
};

SteadyTorques SteadyTorquesOf(const std::vector<Sample>& run, const Scenario& sc) {
  SteadyTorques out;
  std::vector<double> u1;
  fmt::memory_buffer rows;
  fmt::format_to(std::back_inserter(rows), "t,u1,T_L,T_R,u2,wheel_L,wheel_R\n");
  for (const Sample& row : run) {
    if (row.t < 0.5 * sc.duration) continue;
    u1.push_back(row.control.u1);
    fmt::format_to(std::back_inserter(rows), "{},{},{},{},{},{},{}\n", row.t, row.control.u1, row.control.T_L, row.control.T_R,
                   row.control.u2, row.wheel_L, row.wheel_R);
  }
  out.csv = fmt::to_string(rows);
  fmt::memory_buffer spectrum;
  fmt::format_to(std::back_inserter(spectrum), "frequency,amplitude_u1\n");
  for (const SpectrumLine& line : AmplitudeSpectrum(u1, sc.controller.Ts)) {
    fmt::format_to(std::back_inserter(spectrum), "{},{}\n", line.frequency, line.amplitude);
    if (line.frequency > 0 && line.amplitude > out.peak_amplitude) {
      out.peak_amplitude = line.amplitude;
      out.peak_frequency = line.frequency;
    }
  }
  out.spectrum_csv = fmt::to_string(spectrum);
  return out;
}

// Each scenario's steady torques: the last 0.2 s of the nominal run, and the spectrum of u1 over the second half.
std::string TorqueScript(const std::vector<ScenarioRobustness>& results, const Job& job) {
  // The figures before set a key, tics and formats of their own.
  std::string s = "set key default\nset key top right\nset xtics norotate\nset format x '% h'\nunset yrange\n";
  for (const ScenarioRobustness& r : results) {
    const std::string stem = FileStem(r.scenario);
    const double end = job.FindScenario(r.scenario)->duration;
    s += GnuplotOutput("torques_" + stem + ".png");
    s += fmt::format("set multiplot layout 2,1 title {}\nset xrange [{}:{}]\nset xlabel 't (s)'\nset ylabel 'torque (N m)'\n"
                     "plot {} using 1:2 with lines lw 1 title 'u1', '' using 1:3 with lines lw 1 title 'T_L asked', "
                     "'' using 1:4 with lines lw 1 title 'T_R asked', '' using 1:5 with lines lw 1 title 'u2', "
                     "'' using 1:6 with lines lw 1 dt 2 title 'T_L received', '' using 1:7 with lines lw 1 dt 2 title 'T_R received'\n"
                     "set xrange [*:*]\nset logscale y\n"
                     "set xlabel 'frequency (Hz)'\nset ylabel 'amplitude of u1 (N m)'\n"
                     "plot {} using 1:($1 > 0 ? $2 : 1/0) with lines lw 1 title 'u1, second half of the run'\n"
                     "unset logscale y\nset xlabel 't (s)'\nunset multiplot\n",
                     GnuplotQuote(r.scenario + ": nominal run's torques in steady state, asked and received at the wheels"), end - 0.2, end,
                     GnuplotQuote("torques_" + stem + ".csv"), GnuplotQuote("spectrum_" + stem + ".csv"));
  }
  return s;
}

std::string FiguresScript(const std::vector<ScenarioRobustness>& results, const std::vector<int>& params) {
  std::string s = GnuplotPreamble();
  for (const ScenarioRobustness& r : results) {
    const std::string env = GnuplotQuote("envelope_" + FileStem(r.scenario) + ".csv");
    s += GnuplotOutput("envelope_" + FileStem(r.scenario) + ".png");
    s += fmt::format(
        "set multiplot layout 2,1 title {0}\n"
        "set ylabel 'alpha (rad)'\nplot {1} using 1:3:5 with filledcurves fc rgb '#c6dbef' title '5-95 %', "
        "{1} using 1:4 with lines lw 2 lc rgb '#2171b5' title 'median', {1} using 1:2 with lines lw 2 lc rgb 'black' title 'nominal'\n"
        "set ylabel 'e_x (m)'\nplot {1} using 1:7:9 with filledcurves fc rgb '#fdd0a2' title '5-95 %', "
        "{1} using 1:8 with lines lw 2 lc rgb '#d94801' title 'median', {1} using 1:6 with lines lw 2 lc rgb 'black' title 'nominal'\n"
        "unset multiplot\n",
        GnuplotQuote(r.scenario + ": 5-95 % of the samples and the nominal run"), env);
  }
  // settle_all is the column after the parameters, sensors.delay, noise_seed, outcome and the metrics before it.
  const auto metric_names = MetricNames();
  const int settle_col = 2 + static_cast<int>(params.size()) + 3 +
                         static_cast<int>(std::find(metric_names.begin(), metric_names.end(), "settle_all") - metric_names.begin()) + 1;
  s += "set output twbmr_figures.'settling_histogram.png'\nset xlabel 'settle_all (s)'\nset ylabel 'samples'\nset style fill solid 0.6\n"
       "set boxwidth 0.09\nplot ";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::string name = GnuplotQuote(results[i].scenario);
    s += fmt::format("{}'samples.csv' using (strcol(2) eq {} && strcol({}) eq 'completed' ? 0.1*floor(${}/0.1)+0.05 : 1/0):(1) "
                     "smooth frequency with boxes title {}",
                     i ? ", " : "", name, 3 + params.size() + 2, settle_col, name);
  }
  s += "\nset xlabel 't (s)'\n";
  if (!params.empty()) {
    const int cols = std::min<int>(3, static_cast<int>(params.size()));
    const int rows = (static_cast<int>(params.size()) + cols - 1) / cols;
    s += fmt::format("set output twbmr_figures.'settling_vs_parameters.png'\nset multiplot layout {},{} title 'settle_all against each drawn parameter'\n"
                     "set ylabel 'settle_all (s)'\nset format x '%.3g'\nset xtics rotate by 30 right\nset key off\n",
                     rows, cols);
    for (std::size_t p = 0; p < params.size(); ++p) {
      s += fmt::format("set xlabel '{}'\nplot ", RobotParamName(params[p]));
      for (std::size_t i = 0; i < results.size(); ++i) {
        const std::string name = GnuplotQuote(results[i].scenario);
        s += fmt::format("{}'samples.csv' using (strcol(2) eq {} ? ${} : 1/0):{} with points pt 7 ps 0.4 title {}", i ? ", " : "",
                         name, 3 + p, settle_col, name);
      }
      s += "\n";
    }
    s += "unset multiplot\n";
  }
  return s;
}

}  // namespace

std::string SummariseRobustness(const Job& job, const Uncertainty& u, const CostSpec& criteria,
                                const std::vector<ScenarioRobustness>& results, const std::vector<RecordedRun>& nominal,
                                const RobustnessOptions& options) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const std::vector<std::string> quoted = QuotedMetrics(criteria);
  const std::vector<RequirementVerdict> verdicts = JudgeRequirements(criteria, results);
  for (const ScenarioRobustness& r : results) {
    const int n = static_cast<int>(r.runs.size());
    const int falls = static_cast<int>(std::count_if(r.runs.begin(), r.runs.end(), [](const SampleRun& s) {
      return Failed(s.metrics.outcome);
    }));
    const auto [fl, fh] = WilsonInterval(falls, n);
    fmt::format_to(o, "\n### {}\n\nfall rate: {}/{} = {:.4g} (95 % interval {:.4g} to {:.4g})\n\n", r.scenario, falls, n,
                   static_cast<double>(falls) / n, fl, fh);
    if (!criteria.requirements.empty()) {
      fmt::format_to(o, "| requirement | met by | 95 % interval | asked | verdict |\n|---|---:|---:|---:|---|\n");
      for (const RequirementVerdict& v : verdicts) {
        if (v.scenario != r.scenario) continue;
        fmt::format_to(o, "| {} <= {} | {:.4g} | {:.4g} to {:.4g} | {} | {} |\n", v.requirement.metric, v.requirement.max,
                       static_cast<double>(v.met) / v.samples, v.low, v.high, v.requirement.probability, VerdictText(v.verdict));
      }
      fmt::format_to(o, "\n");
    }
    fmt::format_to(o, "| metric (samples that stayed up) | unit | 5 % | 50 % | 95 % |\n|---|---|---:|---:|---:|\n");
    for (const std::string& m : quoted) {
      std::vector<double> v;
      for (const SampleRun& s : r.runs) {
        if (!Failed(s.metrics.outcome)) v.push_back(ReportedMetric(s.metrics, m));
      }
      const auto q = Quantiles(std::move(v), kSpread);
      fmt::format_to(o, "| {} | {} | {:.4g} | {:.4g} | {:.4g} |\n", m, MetricUnit(m), q[0], q[1], q[2]);
    }
  }
  const std::string summary = fmt::to_string(out);
  if (options.out_dir.empty()) return summary;

  const std::vector<int> params = DrawnParameterList(u);
  // Every table first: a signal while they are computed leaves the folder
  // as it was.
  std::vector<std::pair<std::string, std::string>> tables = {{"samples.csv", SamplesCsv(results, params)},
                                                             {"summary.csv", SummaryCsv(results)}};
  std::vector<SteadyTorques> steady;
  if (nominal.size() != results.size()) throw std::logic_error("SummariseRobustness: one nominal run per scenario");
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ScenarioRobustness& r = results[i];
    tables.emplace_back("envelope_" + FileStem(r.scenario) + ".csv", EnvelopeCsv(r));
    steady.push_back(SteadyTorquesOf(nominal[i].rows, *job.FindScenario(r.scenario)));
    tables.emplace_back("torques_" + FileStem(r.scenario) + ".csv", steady.back().csv);
    tables.emplace_back("spectrum_" + FileStem(r.scenario) + ".csv", steady.back().spectrum_csv);
  }
  ThrowIfInterrupted();
  MakeDirectories(options.out_dir, "output");
  for (const auto& [name, text] : tables) WriteFileAtomically(options.out_dir + "/" + name, text);
  const std::string failed = RunGnuplot(options.out_dir, FiguresScript(results, params) + TorqueScript(results, job));
  ThrowIfInterrupted();  // gnuplot was cut too: no report.md that claims its figures
  fmt::memory_buffer md;
  auto m = std::back_inserter(md);
  fmt::format_to(m, "# twbmr robustness: {}\n\nGains `{}`; {} plant samples per scenario, plant seed {}.\n", job.file,
                 options.gains_file, results.empty() ? 0 : results.front().runs.size(), options.seed);
  fmt::format_to(m, "Drawn: {}. One row per sample and scenario in `samples.csv`.\n",
                 params.empty() ? std::string("nothing (sensor noise only)")
                                : fmt::format("{}", fmt::join([&] {
                                    std::vector<std::string> names;
                                    for (int p : params) names.push_back(RobotParamName(p));
                                    return names;
                                  }(), ", ")));
  fmt::format_to(m, "{}\n## Figures\n\n", summary);
  if (!failed.empty()) fmt::format_to(m, "The figures are missing ({}); run `gnuplot figures.gp` here.\n\n", failed);
  for (const ScenarioRobustness& r : results) {
    fmt::format_to(m, "### {}: alpha and e_x over the samples\n\n![envelope {}](envelope_{}.png)\n\n", r.scenario, r.scenario,
                   FileStem(r.scenario));
  }
  fmt::format_to(m, "### Settling times\n\n![settling histogram](settling_histogram.png)\n\n");
  if (!params.empty()) fmt::format_to(m, "### Settling against each drawn parameter\n\n![settling vs parameters](settling_vs_parameters.png)\n");
  fmt::format_to(m, "\n## Steady-state torques of the nominal run\n\nThe torques the controller asks of each wheel and those "
                    "the wheels receive (through the motor's lag, its battery and the gearbox's friction) on the nominal "
                    "plant's run over its last 0.2 s, and the amplitude spectrum of u1 over the run's second half (FFTW).\n\n");
  for (std::size_t i = 0; i < results.size(); ++i) {
    fmt::format_to(m, "### {}: strongest line {:.4g} N m at {:.4g} Hz\n\n![torques {}](torques_{}.png)\n\n", results[i].scenario,
                   steady[i].peak_amplitude, steady[i].peak_frequency, results[i].scenario, FileStem(results[i].scenario));
  }
  WriteFileAtomically(options.out_dir + "/report.md", fmt::to_string(md));
  return summary;
}

}  // namespace twbmr
