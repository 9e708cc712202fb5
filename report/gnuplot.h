// Drawing figures with gnuplot (Debian's gnuplot-nox): the script is written
// beside the figures, so a user without gnuplot can still draw them later.
//
// gnuplot is started without a shell, and it draws into a private folder
// that twbmr made; the figures and gnuplot.log are then moved into the
// output folder only where no link or device stands at their names. Every
// string a job or the command line contributes to a script is given to
// gnuplot as a single-quoted string (GnuplotQuote), where gnuplot expands
// no backquote, no macro and no escape.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

// The terminal and defaults every report script starts with.
std::string GnuplotPreamble();

// `set output` for the figure NAME in the folder the script runs in.
std::string GnuplotOutput(const std::string& name);

// text as a gnuplot single-quoted string, quotes included: a quote doubled,
// line breaks and other control characters replaced by spaces (a line break
// would end gnuplot's command).
std::string GnuplotQuote(const std::string& text);

// A file name stem for a name from a job (a scenario's, a problem's): the
// name itself where it is made of letters, digits and `_ . + -` and does not
// start with a dot; otherwise every other byte written as %XX. So no name
// reaches outside its folder or holds a character a shell or gnuplot treats
// specially.
std::string FileStem(const std::string& name);

// Writes DIR/figures.gp and runs it with DIR as the working directory.
// Returns "" when gnuplot drew every figure, else how it failed (not found,
// or its exit status and the last lines of DIR/gnuplot.log).
std::string RunGnuplot(const std::string& dir, const std::string& script);
// The same for a script of a preamble and figures, each figure from its
// `set output` on: DIR/figures.gp is the whole, and the figures are drawn by
// up to `processes` gnuplot processes at once, figure i by process i mod
// processes, with the same bytes as one process draws.
std::string RunGnuplot(const std::string& dir, const std::string& preamble, const std::vector<std::string>& figures,
                       int processes);

}  // namespace twbmr
