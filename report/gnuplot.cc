#include "report/gnuplot.h"

#include <cstdlib>

#include "io/atomic_file.h"

namespace twbmr {

std::string GnuplotPreamble() {
  return "set terminal pngcairo size 1100,800 font 'sans,11' noenhanced\nset datafile separator ','\n"
         "set key autotitle columnhead\nset grid\nset xlabel 't (s)'\n";
}

bool RunGnuplot(const std::string& dir, const std::string& script) {
  WriteFileAtomically(dir + "/figures.gp", script);
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return false;
  return std::system(("cd '" + dir + "' && gnuplot figures.gp 2>gnuplot.log").c_str()) == 0;
}

}  // namespace twbmr
