// What the controller sees on a robot (docs/model.md §10): each state channel
// measured with a constant bias and Gaussian noise, handed over `delay`
// samples late. Plant, metrics and the fall test keep the true state.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/random.h"
#include "core/state.h"

namespace twbmr {

struct SensorModel {
  std::array<double, kStateSize> noise{};  // std per sample, in the state's order and units
  std::array<double, kStateSize> bias{};   // constant offsets
  int delay = 0;                           // whole samples
  std::uint64_t seed = 1;                  // the noise stream
  bool present = false;                    // false: the controller sees the true state
};

// The measurements of one run, sample by sample.
class Sensors {
 public:
  explicit Sensors(const SensorModel& model) : model_(model), rng_(model.seed), history_(model.delay + 1) {}

  // Measures the true state of sample k (k = 0, 1, ... in order) and returns
  // what the controller gets at k: m_{k-delay}, or m_0 while k < delay. Seven
  // normals are drawn per sample, one per channel whatever its std.
  const State& Measure(int k, const State& truth) {
    State m;
    for (int i = 0; i < kStateSize; ++i) m[i] = truth[i] + model_.bias[i] + model_.noise[i] * rng_.Normal();
    const int slots = static_cast<int>(history_.size());
    history_[k % slots] = m;
    const int seen = k < model_.delay ? 0 : k - model_.delay;
    return history_[seen % slots];
  }

 private:
  SensorModel model_;
  SplitMix64 rng_;
  std::vector<State> history_;  // the last delay + 1 measurements, by sample index modulo their count
};

}  // namespace twbmr
