// The report's "On a robot" section: gain sets compared on one robot's
// Monte-Carlo, from the summary.csv files `twbmr robustness` left in
// DIR/on_robot/<set>/ (scripts/main.sh puts them there).
#pragma once

#include <string>

namespace twbmr {

// The section's Markdown; empty when fewer than two sets were run.
std::string OnARobot(const std::string& dir);

}  // namespace twbmr
