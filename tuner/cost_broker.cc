#include "tuner/cost_broker.h"

#include <algorithm>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>

#include "base/interrupt.h"

namespace twbmr {

CostBroker::CostBroker(int searchers) : slots_(static_cast<std::size_t>(searchers)) {}

CostBroker::CostBroker(int searchers, AsReady as_ready, std::function<bool()> stop)
    : slots_(static_cast<std::size_t>(searchers)),
      workers_(as_ready.workers),
      batch_points_(std::max(1, as_ready.batch_points)),
      direct_(std::move(as_ready.evaluate)),
      stop_(std::move(stop)) {}

std::vector<Evaluation> CostBroker::EvaluateOrStop(const std::vector<CostRequest>& points, bool* stopped,
                                                   std::exception_ptr* error) {
  try {
    return direct_(points);
  } catch (const RunInterrupted&) {
    // A signal cut the runs: the searchers end with their best so far.
    *stopped = true;
  } catch (...) {
    *error = std::current_exception();  // goes up through its searcher; the others stop
  }
  std::lock_guard<std::mutex> lock(mu_);
  stopping_ = true;
  return {};
}

bool CostBroker::Stopping() {
  if (!stopping_ && stop_()) stopping_ = true;
  return stopping_;
}

void CostBroker::Answer(Slot& slot) {
  slot.state = State::kAnswered;
  slot.ready.notify_one();
}

std::vector<Evaluation> CostBroker::EvaluateOwn(std::vector<CostRequest> points) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (Stopping()) throw SearchStopped();
  }
  bool stopped = false;
  std::exception_ptr error;
  std::vector<Evaluation> costs = EvaluateOrStop(points, &stopped, &error);
  if (error) std::rethrow_exception(error);
  if (stopped) throw SearchStopped();
  return costs;
}

void CostBroker::Work() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    wake_workers_.wait(lock, [&] { return BatchReady() || AllDone(); });
    if (queue_.empty()) return;
    const std::vector<std::size_t> taken = TakeBatch();
    bool stopped = Stopping();
    std::exception_ptr error;
    if (!stopped) {
      const std::vector<CostRequest> points = PointsOf(taken);
      lock.unlock();
      std::vector<Evaluation> costs = EvaluateOrStop(points, &stopped, &error);
      lock.lock();
      if (!error && !stopped) ShareOut(taken, costs);
    }
    for (std::size_t s : taken) {
      slots_[s].error = error;
      slots_[s].stopped = stopped;
      Answer(slots_[s]);
    }
  }
}

bool CostBroker::BatchReady() const {
  if (queue_.empty()) return false;
  if (queued_points_ >= static_cast<std::size_t>(batch_points_)) return true;
  return !AnyComputing();  // fewer are queued, and no searcher will add to them
}

bool CostBroker::AnyComputing() const {
  return std::any_of(slots_.begin(), slots_.end(),
                     [](const Slot& s) { return s.state == State::kRunning || s.state == State::kAnswered; });
}

std::vector<CostRequest> CostBroker::PointsOf(const std::vector<std::size_t>& slots) const {
  std::vector<CostRequest> points;
  for (std::size_t s : slots) points.insert(points.end(), slots_[s].points.begin(), slots_[s].points.end());
  return points;
}

void CostBroker::ShareOut(const std::vector<std::size_t>& slots, const std::vector<Evaluation>& costs) {
  std::size_t next = 0;
  for (std::size_t s : slots) {
    Slot& slot = slots_[s];
    slot.answer.assign(costs.begin() + static_cast<std::ptrdiff_t>(next),
                       costs.begin() + static_cast<std::ptrdiff_t>(next + slot.points.size()));
    next += slot.points.size();
  }
}

std::vector<std::size_t> CostBroker::TakeBatch() {
  std::vector<std::size_t> taken;
  std::size_t points = 0;
  while (!queue_.empty() && (taken.empty() || points < static_cast<std::size_t>(batch_points_))) {
    const std::size_t s = queue_.front();
    queue_.pop_front();
    points += slots_[s].points.size();
    queued_points_ -= slots_[s].points.size();
    taken.push_back(s);
  }
  return taken;
}

bool CostBroker::AllDone() const {
  return std::all_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.state == State::kDone; });
}

std::vector<Evaluation> CostBroker::Ask(int s, std::vector<CostRequest> points) {
  if (points.empty()) return {};
  if (direct_ && slots_.size() <= static_cast<std::size_t>(workers_)) return EvaluateOwn(std::move(points));
  std::unique_lock<std::mutex> lock(mu_);
  Slot& slot = slots_[static_cast<std::size_t>(s)];
  slot.points = std::move(points);
  slot.state = State::kWaiting;
  if (direct_) {
    queue_.push_back(static_cast<std::size_t>(s));
    queued_points_ += slot.points.size();
    // Every ask, not only the one that fills a batch: woken at each, a
    // waiting worker keeps its core awake, where one woken only for a full
    // batch waited about five times as long in the polish (docs/speed.md).
    wake_workers_.notify_all();
  } else {
    wake_driver_.notify_one();
  }
  slot.ready.wait(lock, [&] { return slot.state == State::kAnswered; });
  slot.state = State::kRunning;
  if (slot.error) std::rethrow_exception(std::exchange(slot.error, nullptr));
  if (slot.stopped) throw SearchStopped();
  return std::move(slot.answer);
}

void CostBroker::Done(int s) {
  std::lock_guard<std::mutex> lock(mu_);
  slots_[static_cast<std::size_t>(s)].state = State::kDone;
  wake_driver_.notify_one();
  wake_workers_.notify_all();
}

void CostBroker::Serve(const EvaluateBatch& evaluate, const std::function<bool()>& stop) {
  if (direct_) {
    if (slots_.size() > static_cast<std::size_t>(workers_)) {
      // This thread is one of the workers.
      std::vector<std::thread> others;
      try {
        for (int w = 1; w < workers_; ++w) others.emplace_back([this] { Work(); });
      } catch (const std::exception&) {  // std::thread: a system_error
        // No thread to be had: the workers started serve all the same.
      }
      Work();
      for (std::thread& t : others) t.join();
      return;
    }
    // The searchers evaluate for themselves: wait for them all to end.
    std::unique_lock<std::mutex> lock(mu_);
    wake_driver_.wait(lock, [&] { return AllDone(); });
    return;
  }
  std::exception_ptr error;
  for (;;) {
    std::vector<std::size_t> asking;
    std::vector<CostRequest> batch;
    {
      std::unique_lock<std::mutex> lock(mu_);
      // Until no searcher is still computing its next point.
      wake_driver_.wait(lock, [&] { return !AnyComputing(); });
      for (std::size_t i = 0; i < slots_.size(); ++i) {
        if (slots_[i].state == State::kWaiting) asking.push_back(i);
      }
      if (asking.empty()) break;  // every searcher is done
      if (error || stop()) {
        for (std::size_t i : asking) {
          slots_[i].stopped = true;
          Answer(slots_[i]);
        }
        continue;
      }
      batch = PointsOf(asking);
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
    if (!error && !cut) ShareOut(asking, costs);
    for (std::size_t i : asking) {
      slots_[i].stopped = error || cut;
      Answer(slots_[i]);
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace twbmr
