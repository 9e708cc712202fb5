#include "batch/striped_tasks.h"

#include <map>

#include "batch/processes.h"

namespace twbmr {

std::vector<std::vector<double>> StripedOverProcesses(int n, const std::function<std::optional<std::vector<double>>(int)>& task) {
  // Each finished task travels as [index, length, row...].
  std::vector<double> mine;
  for (int i = ProcessRank(); i < n; i += ProcessCount()) {
    const std::optional<std::vector<double>> row = task(i);
    if (!row) break;
    mine.push_back(i);
    mine.push_back(static_cast<double>(row->size()));
    mine.insert(mine.end(), row->begin(), row->end());
  }
  const std::vector<double> all = AllGatherDoubles(mine);
  std::map<int, std::vector<double>> by_index;
  for (std::size_t at = 0; at + 2 <= all.size();) {
    const int index = static_cast<int>(all[at]);
    const std::size_t length = static_cast<std::size_t>(all[at + 1]);
    if (at + 2 + length > all.size()) break;
    by_index[index].assign(all.begin() + static_cast<long>(at + 2), all.begin() + static_cast<long>(at + 2 + length));
    at += 2 + length;
  }
  std::vector<std::vector<double>> rows;
  for (int i = 0; by_index.count(i); ++i) rows.push_back(by_index[i]);
  return rows;
}

}  // namespace twbmr
