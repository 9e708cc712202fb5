// A figures file (`twbmr report --figures FILE`): the figures a report draws
// from its scenarios' runs, panel by panel, and the pictures other commands
// left in the report's folder. configs/paper_figures.yaml holds the paper's
// Figs. 3-7. A report given none draws each scenario on its own.
//
//   figures:
//     - file: fig3_balance.png                    # written beside report.md
//       heading: "Fig. 3: Balancing from alpha(0) = {balance.alpha0} rad"
//       title: "Balancing from alpha(0) = {balance.alpha0} rad"  # above the panels; default: heading
//       layout: [2, 1]                            # rows, columns of panels
//       panels:
//         - ylabel: position error (m)            # also xlabel (default "t (s)"), title,
//           xrange: [0, 0.5]                      # and the t (or x) range drawn
//           curves:
//             - {scenario: balance, y: e_x, title: e_x}   # x: t unless given; columns of the run CSV
//             - {scenario: track, x: x_d, y: y_d, title: reference, dashed: true}
//             - {scenario: balance, y: T_L, title: T_L, thin: true}  # thin: torques that chatter
//   pictures:                                     # shown when the file stands in the folder
//     - {file: pareto/sweep.png, heading: "Settling time against the overshoot bound"}
//
// Text may name a scenario's setting as {SCENARIO.QUANTITY}: alpha0, beta0,
// x0, y0 (its initial state), V_d (its reference speed at t = 0), m_p (its
// true plant's body mass) and disturbance ("d = 1 sin(40 t) on u1", or "no
// disturbance").
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace twbmr {

struct FigureCurve {
  std::string scenario;
  std::string x = "t", y;  // run CSV columns
  std::string title;
  bool dashed = false, thin = false;
};

struct FigurePanel {
  std::string title, xlabel = "t (s)", ylabel;
  std::optional<std::pair<double, double>> xrange;
  std::vector<FigureCurve> curves;
};

struct FigureSpec {
  std::string where;  // "file:line:col: figures[i]", for errors found against a job
  std::string file, heading, title;
  int rows = 1, cols = 1;
  std::vector<FigurePanel> panels;
};

struct Picture {
  std::string file, heading;
};

struct FiguresFile {
  std::string file;
  std::vector<FigureSpec> figures;
  std::vector<Picture> pictures;
};

// A scenario setting's name inside braces, as text may hold it.
inline constexpr const char* kFigureQuantities[] = {"alpha0", "beta0", "x0", "y0", "V_d", "m_p", "disturbance"};

// The {SCENARIO.QUANTITY} references of text, in order, as (scenario,
// quantity); an empty optional when a brace is unmatched or a quantity is
// not one of kFigureQuantities.
std::optional<std::vector<std::pair<std::string, std::string>>> FigureReferences(const std::string& text);

// InputError naming the file, line and key for anything malformed: an
// unknown column, a figure file name outside the folder, an unknown
// quantity, a layout its panels do not fit.
FiguresFile ReadFiguresFile(const std::string& path);

}  // namespace twbmr
