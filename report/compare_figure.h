// The figure of a comparison of controllers (twbmr compare): one panel a
// metric, each seed's value as a point above its controller's name, drawn
// from the study's compare.csv.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

// A metric to draw and its column in compare.csv (1-based, as gnuplot counts).
struct ComparedMetric {
  std::string name;
  int column = 0;
};

// Draws DIR/compare.png from DIR/compare.csv (columns controller, seed, then
// the metrics). Returns "" when drawn, else why not.
std::string DrawCompareFigure(const std::string& dir, const std::vector<std::string>& controllers,
                              const std::vector<ComparedMetric>& metrics);

}  // namespace twbmr
