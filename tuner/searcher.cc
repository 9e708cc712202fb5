#include "tuner/searcher.h"

#include <algorithm>

namespace twbmr {

Searcher::Searcher(CostBroker* broker, int slot, const SearchSpace& space, int stage, int start,
                   const std::vector<HistoryRow>* replay)
    : broker_(broker), slot_(slot), space_(space), stage_(stage), start_(start), replay_(replay) {}

// The checkpoint's row for the evaluation `ahead` places after the recorded
// ones, if it is of this very point.
const HistoryRow* Searcher::Replayed(const std::vector<double>& z, std::size_t ahead) const {
  const std::size_t next = result_.history.size() + ahead;
  if (!replay_ || next >= replay_->size()) return nullptr;
  const HistoryRow& row = (*replay_)[next];
  if (row.z.size() != z.size() || !std::equal(row.z.begin(), row.z.end(), z.begin())) return nullptr;
  return &row;
}

void Searcher::Record(const std::vector<double>& z, double cost, const std::string& outcome, bool stays_up,
                      bool replayed) {
  result_.history.push_back({stage_, start_, static_cast<int>(result_.history.size()), cost, outcome, z, stays_up});
  if (!replayed && on_record_ && *on_record_) (*on_record_)(result_.history.back());
  ++spent_;
  if (cost < result_.best_cost) {
    result_.best_cost = cost;
    result_.z_best = z;
    result_.best_stays_up = stays_up;
  }
}

std::vector<double> Searcher::Costs(const std::vector<std::vector<double>>& points) {
  const long left = std::max(0L, budget_ - spent_);
  const std::size_t n = std::min(points.size(), static_cast<std::size_t>(left));
  // The replayed ones, and the rest asked in one batch; pruned against this
  // start's best before the batch.
  std::vector<const HistoryRow*> replayed(n, nullptr);
  std::vector<CostRequest> ask;
  for (std::size_t i = 0; i < n; ++i) {
    replayed[i] = Replayed(points[i], i);
    if (!replayed[i]) ask.push_back({space_.ToGainSet(points[i].data()), space_.AppliesOptions(), result_.best_cost});
  }
  std::vector<Evaluation> answers;
  try {
    answers = broker_->Ask(slot_, std::move(ask));
  } catch (const SearchStopped&) {
    result_.interrupted = true;
    throw;
  }
  std::vector<double> costs;
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (replayed[i]) {
      ++result_.replayed;
      Record(points[i], replayed[i]->cost, replayed[i]->outcome, replayed[i]->stays_up, true);
    } else {
      Record(points[i], answers[next].cost, answers[next].Describe(), answers[next].StaysUp(), false);
      ++next;
    }
    costs.push_back(result_.history.back().cost);
  }
  if (n < points.size()) throw BudgetSpent();
  return costs;
}

}  // namespace twbmr
