// twbmr bench --search FILE: search strategies compared at equal evaluation
// budgets, several seeds each, on the stages FILE names (bench/search.yaml).
#pragma once

#include <string>
#include <vector>

namespace twbmr {

// problems, strategies: run only those of FILE's (empty: all).
int RunSearchBench(const std::string& file, const std::string& out, int threads, bool progress,
                   const std::vector<std::string>& problems = {}, const std::vector<std::string>& strategies = {});

}  // namespace twbmr
