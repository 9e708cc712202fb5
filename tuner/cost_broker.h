// Searchers in lockstep: each searcher of a stage (an NLopt or pagmo run from
// one start) runs in a thread of its own and asks for the costs of its points;
// the broker waits until every searcher still running has asked, then has the
// batch evaluator evaluate all their points at once. A searcher's points
// depend only on its own costs, and its pruning bound is its own best, so a
// stage's result does not depend on the number of workers or on timing.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "batch/cost_batch.h"

namespace twbmr {

// Thrown out of Ask when the run stops (SIGINT/SIGTERM, --stop-after, or an
// error in another searcher): the searcher ends, keeping its best so far.
class SearchStopped : public std::runtime_error {
 public:
  SearchStopped() : std::runtime_error("search stopped") {}
};

class CostBroker {
 public:
  // evaluate: one batch, in order; stop: asked before each batch.
  using EvaluateBatch = std::function<std::vector<Evaluation>(const std::vector<CostRequest>&)>;

  explicit CostBroker(int searchers);

  // From searcher s: the costs of its points, once the batch holding them
  // has been evaluated. Throws SearchStopped when the run stops.
  std::vector<Evaluation> Ask(int s, std::vector<CostRequest> points);
  // From searcher s, once, when it has ended (normally or not).
  void Done(int s);

  // On the driving thread, while the searchers run: serves batches until
  // every searcher is done. Rethrows the first error of an evaluation.
  void Serve(const EvaluateBatch& evaluate, const std::function<bool()>& stop);

 private:
  enum class State { kRunning, kWaiting, kAnswered, kDone };
  struct Slot {
    State state = State::kRunning;
    std::vector<CostRequest> points;
    std::vector<Evaluation> answer;
    bool stopped = false;
  };

  std::mutex mu_;
  std::condition_variable wake_driver_, wake_searchers_;
  std::vector<Slot> slots_;
};

}  // namespace twbmr
