// twbmr bench --search FILE: search strategies compared at equal evaluation
// budgets, several seeds each, on the stages FILE names (bench/search.yaml).
#pragma once

#include <string>

namespace twbmr {

int RunSearchBench(const std::string& file, const std::string& out, int threads, bool progress);

}  // namespace twbmr
