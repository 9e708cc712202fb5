#include "report/figures.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/input_error.h"
#include "io/csv_columns.h"
#include "io/run_csv.h"
#include "report/gnuplot.h"

namespace twbmr {
namespace {

// The run CSV's column of that name, 1-based for gnuplot (the file's
// reader refused any other name).
int Col(const std::string& name) { return RunCsvColumn(name) + 1; }

std::string Curve(const FigureCurve& c) {
  return fmt::format("{} using {}:{} with lines lw {}{} title {}", GnuplotQuote("data/" + FileStem(c.scenario) + ".csv"),
                     Col(c.x), Col(c.y), c.thin ? "0.5" : "2", c.dashed ? " dt 2" : "", GnuplotQuote(c.title));
}

// gnuplot keeps labels, titles and ranges from one plot to the next: each
// panel sets what differs from the one before, so that it shows its own.
// Every figure starts with the x label "t (s)" and no title.
std::string PanelsScript(const FigureSpec& f) {
  std::string s = fmt::format("set multiplot layout {},{} title {}\n", f.rows, f.cols, GnuplotQuote(f.title));
  std::string xlabel = "t (s)", title;
  const std::string* ylabel = nullptr;
  for (const FigurePanel& p : f.panels) {
    if (p.xlabel != xlabel) s += "set xlabel " + GnuplotQuote(p.xlabel) + "\n";
    if (!ylabel || p.ylabel != *ylabel) s += p.ylabel.empty() ? "unset ylabel\n" : "set ylabel " + GnuplotQuote(p.ylabel) + "\n";
    if (p.title != title) s += p.title.empty() ? "unset title\n" : "set title " + GnuplotQuote(p.title) + "\n";
    xlabel = p.xlabel;
    ylabel = &p.ylabel;
    title = p.title;
    if (p.xrange) s += fmt::format("set xrange [{}:{}]\n", p.xrange->first, p.xrange->second);
    std::vector<std::string> curves;
    for (const FigureCurve& c : p.curves) curves.push_back(Curve(c));
    s += "plot " + fmt::format("{}", fmt::join(curves, ", ")) + "\n";
    if (p.xrange) s += "set xrange [*:*]\n";
  }
  return s + "unset multiplot\n";
}

Figure Drawn(const FigureSpec& f) {
  Figure figure{f.file, f.heading, PanelsScript(f), {}};
  for (const FigurePanel& p : f.panels) {
    for (const FigureCurve& c : p.curves) {
      if (std::find(figure.needs.begin(), figure.needs.end(), c.scenario) == figure.needs.end()) figure.needs.push_back(c.scenario);
    }
  }
  return figure;
}

const Scenario& ScenarioNamed(const Job& job, const std::string& name, const FigureSpec& f) {
  const Scenario* sc = job.FindScenario(name);
  if (!sc) throw InputError(f.where + ": scenario '" + name + "' is not a scenario of " + job.file);
  return *sc;
}

std::string Quantity(const Scenario& sc, const std::string& quantity) {
  if (quantity == "alpha0") return fmt::format("{:.4g}", sc.initial[kAlpha]);
  if (quantity == "beta0") return fmt::format("{:.4g}", sc.initial[kBeta]);
  if (quantity == "x0") return fmt::format("{:.4g}", sc.initial[kX]);
  if (quantity == "y0") return fmt::format("{:.4g}", sc.initial[kY]);
  if (quantity == "V_d") return fmt::format("{:.4g}", sc.reference.Evaluate(0).V_d);
  if (quantity == "m_p") return fmt::format("{:.4g}", sc.plant.m_p);
  if (sc.disturbance.amplitude == 0) return "no disturbance";
  return fmt::format("d = {:.4g} sin({:.4g} t) on {}", sc.disturbance.amplitude, sc.disturbance.frequency,
                     sc.disturbance.channel == Channel::kU1 ? "u1" : "u2");
}

// text with each {SCENARIO.QUANTITY} replaced by the job's value.
std::string Filled(const std::string& text, const Job& job, const FigureSpec& f) {
  std::string out;
  std::size_t from = 0;
  const auto refs = FigureReferences(text);  // checked when the file was read
  for (const auto& [scenario, quantity] : *refs) {
    const std::size_t open = text.find('{', from);
    out += text.substr(from, open - from) + Quantity(ScenarioNamed(job, scenario, f), quantity);
    from = text.find('}', open) + 1;
  }
  return out + text.substr(from);
}

}  // namespace

std::vector<Figure> FiguresOf(const FiguresFile& file, const Job& job) {
  std::vector<Figure> figures;
  for (FigureSpec f : file.figures) {
    f.heading = Filled(f.heading, job, f);
    f.title = Filled(f.title, job, f);
    for (FigurePanel& p : f.panels) {
      p.title = Filled(p.title, job, f);
      for (FigureCurve& c : p.curves) {
        ScenarioNamed(job, c.scenario, f);
        c.title = Filled(c.title, job, f);
      }
    }
    figures.push_back(Drawn(f));
  }
  return figures;
}

Figure ConvergenceFigure(const std::string& history_file) {
  std::string marks, stage;
  int n = 0;
  for (const auto& row : ReadCsvColumns<2>(history_file, {"evaluation", "stage"})) {
    if (row.cells[1] == stage) continue;
    stage = row.cells[1];
    // Short stages sit close together: their names step down the graph.
    marks += fmt::format("set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 2 lc rgb 'gray40'\n"
                         "set label {1} at {0}, graph {2} offset 0.5, 0 font ',9'\n",
                         row.cells[0], GnuplotQuote(stage), 0.96 - 0.06 * (n++ % 4));
  }
  return {"convergence.png", "Tuning convergence",
          "set datafile separator ','\nset logscale y\nset xlabel 'evaluation'\nset ylabel 'best cost so far'\n"
          "set title 'Tuning convergence, stage by stage'\n" + marks +
              "plot 'history.csv' using 1:5 every ::1 with lines lw 2 title 'best so far (resets at each stage)'\n"
              "unset logscale y\nunset arrow\nunset label\n",
          {}};
}

Figure ScenarioFigure(const std::string& scenario) {
  const auto curve = [&](const char* y, const char* title, bool thin = false) {
    return FigureCurve{scenario, "t", y, title, false, thin};
  };
  FigureSpec f;
  f.file = "scenario_" + FileStem(scenario) + ".png";
  f.heading = f.title = "Scenario " + scenario;
  f.rows = 3;
  f.panels = {{"", "t (s)", "error (m, rad)", std::nullopt, {curve("e_x", "e_x (m)"), curve("e_y", "e_y (m)"), curve("e_beta", "e_beta (rad)")}},
              {"", "t (s)", "v (m/s), alpha (rad)", std::nullopt, {curve("v", "v (m/s)"), curve("alpha", "alpha (rad)")}},
              {"", "t (s)", "torque (N m)", std::nullopt, {curve("T_L", "T_L", true), curve("T_R", "T_R", true)}}};
  return Drawn(f);
}

}  // namespace twbmr
