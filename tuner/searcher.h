// One searcher of a stage: a run of the stage's optimizers from one start.
// Whatever the optimizer (NLopt, pagmo), its points go through here: they are
// replayed from a checkpoint where it has them, else asked of the broker,
// recorded in the start's history, and counted against the budget.
#pragma once

#include <functional>
#include <stdexcept>
#include <vector>

#include "tuner/cost_broker.h"
#include "tuner/search_space.h"

namespace twbmr {

struct HistoryRow {
  int stage = 0;
  int start = 0;       // -1: the stage's screening design
  int evaluation = 0;  // within the start
  double cost = 0;
  std::string outcome;    // Evaluation::Describe(), as the history and the checkpoint write it
  std::vector<double> z;  // the point, in search coordinates (checkpoints replay it)
  bool stays_up = false;  // every run completed (Evaluation::StaysUp())
};

struct StartResult {
  std::vector<double> z_best;
  double best_cost = std::numeric_limits<double>::infinity();
  bool best_stays_up = false;  // the best point's runs all completed
  std::vector<HistoryRow> history;
  std::vector<std::string> terminations;  // one per optimizer
  bool interrupted = false;
  int replayed = 0;  // evaluations taken from a checkpoint instead of simulated
  int rounds = 0;    // rounds of successive halving it ran in
};

// Thrown when an optimizer's evaluation budget is spent (population methods
// stop there exactly, mid-generation if need be).
class BudgetSpent : public std::runtime_error {
 public:
  BudgetSpent() : std::runtime_error("evaluation budget spent") {}
};

class Searcher {
 public:
  Searcher(CostBroker* broker, int slot, const SearchSpace& space, int stage, int start,
           const std::vector<HistoryRow>* replay);

  // The costs of points in search coordinates. Throws SearchStopped when the
  // run stops, BudgetSpent once the current budget is used up (the points
  // within it are evaluated and recorded first).
  std::vector<double> Costs(const std::vector<std::vector<double>>& points);
  double Cost(const std::vector<double>& z) { return Costs({z}).front(); }

  // Evaluations the next optimizer may spend.
  void SetBudget(long evaluations) { budget_ = evaluations; }
  long Spent() const { return spent_; }

  // Called with each new evaluation as it is recorded (not with replayed
  // ones); from this searcher's thread.
  void OnRecord(const std::function<void(const HistoryRow&)>* sink) { on_record_ = sink; }

  // Continues an earlier round's start: its history (the checkpoint's rows
  // are replayed after it), its best and its count of evaluations.
  void Resume(StartResult earlier) {
    result_ = std::move(earlier);
    spent_ = static_cast<long>(result_.history.size());
  }

  const SearchSpace& space() const { return space_; }
  StartResult& result() { return result_; }

 private:
  void Record(const std::vector<double>& z, double cost, const std::string& outcome, bool stays_up, bool replayed);
  const HistoryRow* Replayed(const std::vector<double>& z, std::size_t ahead) const;

  CostBroker* broker_;
  int slot_;
  const SearchSpace& space_;
  int stage_, start_;
  const std::vector<HistoryRow>* replay_;
  const std::function<void(const HistoryRow&)>* on_record_ = nullptr;
  long budget_ = 0, spent_ = 0;
  StartResult result_;
};

}  // namespace twbmr
