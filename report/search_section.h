// The report's account of the search that found its set: where each
// stage's starts ended (DIR/starts.csv) and, for a tuning over seeds, each
// seed's final cost (DIR/seeds.csv), with the best, median and worst.
#pragma once

#include <string>

namespace twbmr {

// "## The search" for the folder's starts.csv and seeds.csv; "" when it has neither.
std::string SearchSection(const std::string& dir);

}  // namespace twbmr
