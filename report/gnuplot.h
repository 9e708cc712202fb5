// Drawing figures with gnuplot (Debian's gnuplot-nox): the script is written
// beside the figures, so a user without gnuplot can still draw them later.
#pragma once

#include <string>

namespace twbmr {

// The terminal and defaults every report script starts with.
std::string GnuplotPreamble();

// Writes DIR/figures.gp and runs it in DIR; false when gnuplot is missing or
// failed (its messages are in DIR/gnuplot.log).
bool RunGnuplot(const std::string& dir, const std::string& script);

}  // namespace twbmr
