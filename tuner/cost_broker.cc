#include "tuner/cost_broker.h"

#include <algorithm>
#include <exception>

#include "base/interrupt.h"

namespace twbmr {

CostBroker::CostBroker(int searchers) : slots_(static_cast<std::size_t>(searchers)) {}

CostBroker::CostBroker(int searchers, int workers, EvaluateBatch evaluate, std::function<bool()> stop)
    : slots_(static_cast<std::size_t>(searchers)),
      free_workers_(workers),
      direct_(std::move(evaluate)),
      stop_(std::move(stop)) {}

std::vector<Evaluation> CostBroker::AskWhenReady(std::vector<CostRequest> points) {
  {
    std::unique_lock<std::mutex> lock(mu_);
    wake_searchers_.wait(lock, [&] { return free_workers_ > 0 || stopping_; });
    if (!stopping_ && stop_()) stopping_ = true;
    if (stopping_) {
      wake_searchers_.notify_all();
      throw SearchStopped();
    }
    --free_workers_;
  }
  std::vector<Evaluation> costs;
  try {
    costs = direct_(points);
  } catch (const RunInterrupted&) {
    // A signal cut the runs: this searcher ends with its best so far, as
    // the others do at their next point.
    std::lock_guard<std::mutex> lock(mu_);
    ++free_workers_;
    stopping_ = true;
    wake_searchers_.notify_all();
    throw SearchStopped();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    ++free_workers_;
    stopping_ = true;  // the others stop; this error goes up through its searcher
    wake_searchers_.notify_all();
    throw;
  }
  std::lock_guard<std::mutex> lock(mu_);
  ++free_workers_;
  wake_searchers_.notify_one();
  return costs;
}

std::vector<Evaluation> CostBroker::Ask(int s, std::vector<CostRequest> points) {
  if (points.empty()) return {};
  if (direct_) return AskWhenReady(std::move(points));
  std::unique_lock<std::mutex> lock(mu_);
  Slot& slot = slots_[static_cast<std::size_t>(s)];
  slot.points = std::move(points);
  slot.state = State::kWaiting;
  wake_driver_.notify_one();
  wake_searchers_.wait(lock, [&] { return slot.state == State::kAnswered; });
  slot.state = State::kRunning;
  if (slot.stopped) throw SearchStopped();
  return std::move(slot.answer);
}

void CostBroker::Done(int s) {
  std::lock_guard<std::mutex> lock(mu_);
  slots_[static_cast<std::size_t>(s)].state = State::kDone;
  wake_driver_.notify_one();
}

void CostBroker::Serve(const EvaluateBatch& evaluate, const std::function<bool()>& stop) {
  if (direct_) {
    // The searchers evaluate for themselves: wait for them all to end.
    std::unique_lock<std::mutex> lock(mu_);
    wake_driver_.wait(lock, [&] {
      return std::all_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.state == State::kDone; });
    });
    return;
  }
  std::exception_ptr error;
  for (;;) {
    std::vector<std::size_t> asking;
    std::vector<CostRequest> batch;
    {
      std::unique_lock<std::mutex> lock(mu_);
      // Until no searcher is still computing its next point.
      wake_driver_.wait(lock, [&] {
        for (const Slot& s : slots_) {
          if (s.state == State::kRunning || s.state == State::kAnswered) return false;
        }
        return true;
      });
      for (std::size_t i = 0; i < slots_.size(); ++i) {
        if (slots_[i].state == State::kWaiting) asking.push_back(i);
      }
      if (asking.empty()) break;  // every searcher is done
      const bool stopping = error || stop();
      for (std::size_t i : asking) {
        if (stopping) {
          slots_[i].stopped = true;
          slots_[i].state = State::kAnswered;
        } else {
          batch.insert(batch.end(), slots_[i].points.begin(), slots_[i].points.end());
        }
      }
      if (stopping) {
        wake_searchers_.notify_all();
        continue;
      }
    }
    std::vector<Evaluation> costs;
    bool cut = false;  // by a signal: the batch is lost, the searchers stop
    try {
      costs = evaluate(batch);
    } catch (const RunInterrupted&) {
      cut = true;
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu_);
    std::size_t next = 0;
    for (std::size_t i : asking) {
      Slot& slot = slots_[i];
      if (error || cut) {
        slot.stopped = true;
      } else {
        slot.answer.assign(costs.begin() + static_cast<std::ptrdiff_t>(next),
                           costs.begin() + static_cast<std::ptrdiff_t>(next + slot.points.size()));
        next += slot.points.size();
      }
      slot.state = State::kAnswered;
    }
    wake_searchers_.notify_all();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace twbmr
