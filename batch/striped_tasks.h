// Tasks striped over the processes of a run: rank r of N runs tasks r, r +
// N, r + 2N, ..., and every rank gets every task's row back, in task order.
// A sweep's points travel so; one process runs them all.
#pragma once

#include <functional>
#include <optional>
#include <vector>

namespace twbmr {

// task(i) returns its row of doubles, or nullopt to stop this rank there (an
// interrupt). The rows come back in task order, up to the first task no
// rank finished. A collective: every rank calls it with the same n.
std::vector<std::vector<double>> StripedOverProcesses(int n, const std::function<std::optional<std::vector<double>>(int)>& task);

}  // namespace twbmr
