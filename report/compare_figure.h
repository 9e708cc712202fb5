// The figure of a comparison of controllers (twbmr compare): one panel a
// metric, each seed's value as a point above its controller's name, drawn
// from the study's compare.csv.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

// Draws DIR/compare.png from DIR/compare.csv (columns controller, seed, then
// the metrics in order). Returns "" when drawn, else why not.
std::string DrawCompareFigure(const std::string& dir, const std::vector<std::string>& controllers,
                              const std::vector<std::string>& metrics);

}  // namespace twbmr
