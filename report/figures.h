// The figures of a report as gnuplot commands: those a figures file
// describes (io/figures_file.h), the tuning convergence, and one figure of
// its own for each scenario no other figure draws.
#pragma once

#include <string>
#include <vector>

#include "io/figures_file.h"
#include "job/job.h"

namespace twbmr {

struct Figure {
  std::string file, heading;
  std::string script;               // gnuplot commands after `set output`
  std::vector<std::string> needs;  // the scenarios it draws
};

// The figures of `file` with their text's {SCENARIO.QUANTITY} filled in from
// the job; an InputError naming the figure where a scenario it names is not
// the job's.
std::vector<Figure> FiguresOf(const FiguresFile& file, const Job& job);

// The tuning history's best cost against the evaluation, with a dashed line
// where each stage begins (history_file: the history in the report folder,
// drawn as 'history.csv').
Figure ConvergenceFigure(const std::string& history_file);

// Errors, tilt and speed, and torques of one scenario.
Figure ScenarioFigure(const std::string& scenario);

}  // namespace twbmr
