// The searchers of a stage (each an NLopt or pagmo run from one start) run in
// threads of their own and ask the broker for the costs of their points. A
// searcher's points depend only on its own costs, and its pruning bound is its
// own best, so a stage's result depends neither on the number of workers nor
// on timing, and the broker may serve them in either of two ways:
// - lockstep: it waits until every searcher still running has asked, then
//   has the batch evaluator evaluate all their points at once (what an
//   evaluator that ships batches elsewhere needs, and what gives the search
//   benchmark its evaluation order);
// - as ready: no worker waits for another's batch. With no more searchers
//   than workers, each searcher evaluates its own points on its own thread.
//   With more, `workers` threads take the searchers' requests in the order
//   they come, each gathering a batch of at least `batch_points` points (a
//   vector's lanes) or, when fewer are queued, all there are once no
//   searcher is still computing its next point. Two workers so run two
//   groups of searchers at their own pace, where lockstep holds both at
//   every step's slowest run.
//   With batches of one point a worker takes the next request without
//   sleeping between two: a worker that handed its place to a woken
//   searcher instead would leave its core idle for the wake-up, about a
//   tenth of a balancing stage's time on a 2-core virtual machine.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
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

  // Lockstep over the searchers.
  explicit CostBroker(int searchers);
  // As ready: at most `workers` evaluations at once, each of at least
  // batch_points points where the queue holds them, each by `evaluate` (it
  // must be safe to call concurrently). No workers: lockstep.
  struct AsReady {
    int workers = 0;
    int batch_points = 1;
    EvaluateBatch evaluate;
  };
  // As ready; stop is asked before each evaluation.
  CostBroker(int searchers, AsReady as_ready, std::function<bool()> stop);

  // From searcher s: the costs of its points, once the batch holding them
  // has been evaluated. Throws SearchStopped when the run stops.
  std::vector<Evaluation> Ask(int s, std::vector<CostRequest> points);
  // From searcher s, once, when it has ended (normally or not).
  void Done(int s);

  // On the driving thread, while the searchers run: serves batches until
  // every searcher is done (as ready: is one of the workers, or only waits
  // for the searchers to end). Rethrows the first error of an evaluation
  // (as ready: the searcher that asked for it rethrows it).
  void Serve(const EvaluateBatch& evaluate, const std::function<bool()>& stop);

 private:
  enum class State { kRunning, kWaiting, kAnswered, kDone };
  struct Slot {
    State state = State::kRunning;
    std::vector<CostRequest> points;
    std::vector<Evaluation> answer;
    bool stopped = false;
    std::exception_ptr error;       // as ready: the error of its evaluation
    std::condition_variable ready;  // answered, by a worker or the driver
  };

  std::vector<Evaluation> EvaluateOwn(std::vector<CostRequest> points);
  // With mu_ held: whether the run stops (asking stop_ until it does).
  bool Stopping();
  // With mu_ held: the slot's answer (or stop) is there; wakes its searcher.
  void Answer(Slot& slot);
  void Work();
  bool AllDone() const;
  // With mu_ held: whether a worker may take a batch from the queue.
  bool BatchReady() const;
  // With mu_ held: whether a searcher is computing its next point (it may
  // still ask).
  bool AnyComputing() const;
  // With mu_ held: the slots' points, in order; and each slot's share of
  // their costs as its answer.
  std::vector<CostRequest> PointsOf(const std::vector<std::size_t>& slots) const;
  void ShareOut(const std::vector<std::size_t>& slots, const std::vector<Evaluation>& costs);
  // With mu_ held: the queue's first requests, whole, up to batch_points_
  // points (at least one request).
  std::vector<std::size_t> TakeBatch();
  // Evaluates, telling how it ended: an error, a signal's cut (stopped) or
  // costs. Marks the run stopping unless costs came.
  std::vector<Evaluation> EvaluateOrStop(const std::vector<CostRequest>& points, bool* stopped,
                                         std::exception_ptr* error);

  std::mutex mu_;
  std::condition_variable wake_driver_, wake_workers_;
  std::vector<Slot> slots_;
  // As ready: the workers, the searchers waiting for one (in the order they
  // asked), the evaluation, and whether the run stops.
  int workers_ = 0;
  int batch_points_ = 1;
  std::deque<std::size_t> queue_;
  std::size_t queued_points_ = 0;
  EvaluateBatch direct_;
  std::function<bool()> stop_;
  bool stopping_ = false;
};

}  // namespace twbmr
