#include "objectives/log_data.h"

#include <algorithm>

#include "base/statistics.h"

namespace twbmr {
void FindSegments(LogData* log, double max_gap) {
  std::vector<double> periods;
  for (int k = 0; k + 1 < log->size(); ++k) periods.push_back(log->h(k));
  log->segments.clear();
  if (periods.empty()) return;
  log->Ts = Median(periods);
  log->period_min = log->period_max = log->Ts;
  int first = 0;
  for (int k = 0; k + 1 < log->size(); ++k) {
    if (log->h(k) > max_gap * log->Ts) {
      log->segments.emplace_back(first, k + 1);
      first = k + 1;
      continue;
    }
    log->period_min = std::min(log->period_min, log->h(k));
    log->period_max = std::max(log->period_max, log->h(k));
  }
  log->segments.emplace_back(first, log->size());
}

}  // namespace twbmr
