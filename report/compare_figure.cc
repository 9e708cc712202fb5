#include "report/compare_figure.h"

#include <cmath>

#include <fmt/format.h>

#include "report/gnuplot.h"

namespace twbmr {

std::string DrawCompareFigure(const std::string& dir, const std::vector<std::string>& controllers,
                              const std::vector<ComparedMetric>& metrics) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(metrics.size()))));
  const int rows = (static_cast<int>(metrics.size()) + columns - 1) / columns;
  std::string s = GnuplotPreamble() + GnuplotOutput("compare.png");
  s += fmt::format("set datafile separator ','\nunset xlabel\nset multiplot layout {},{} title {}\nset key off\n", rows, columns,
                   GnuplotQuote("Each controller tuned from the same seeds: one point a seed"));
  s += fmt::format("set xrange [0.5:{}.5]\nset xtics (", controllers.size());
  for (std::size_t c = 0; c < controllers.size(); ++c) s += fmt::format("{}{} {}", c ? ", " : "", GnuplotQuote(controllers[c]), c + 1);
  s += ")\n";
  // A controller's index from its name in the first column; a point a seed,
  // spread a little sideways so that equal values stay visible.
  std::string index = "(";
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    index += fmt::format("strcol(1) eq {} ? {} : ", GnuplotQuote(controllers[c]), c + 1);
  }
  index += "NaN)";
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    s += fmt::format("set title {}\nplot 'compare.csv' every ::1 using ({} + 0.02 * (column(2) - 4)):{} with points pt 7 ps 1.2\n",
                     GnuplotQuote(metrics[m].name), index, metrics[m].column);
  }
  return RunGnuplot(dir, s + "unset multiplot\n");
}

}  // namespace twbmr
