// The sensors (docs/model.md §10), the measurement filter and the motor's
// lag (§12), lane by lane (core/lane_kernel.cc includes it inside the
// namespace of one instruction set, after core/lane_vector-inl.h). Included
// once, by lane_kernel.cc only.

// Bias, noise and delay of the sensors (docs/model.md §10), lane by lane.
class LaneSensors {
 public:
  LaneSensors(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n)
      : rng_(SeedsOf(lanes, n)), history_(static_cast<std::size_t>(shared.delay + 1)) {
    for (int c = 0; c < kStateSize; ++c) {
      noise_[c] = Gather(n, [&](int i) { return lanes[i].noise[c]; });
      bias_[c] = Gather(n, [&](int i) { return lanes[i].bias[c]; });
    }
    // The lanes by delay (padding lanes take lane 0's): one group in the
    // usual batch, a few where the delay is drawn per sample.
    for (int i = 0; i < Width(); ++i) {
      const int d = lanes[i < n ? i : 0].delay;
      auto group = std::find_if(delays_.begin(), delays_.end(), [&](const auto& g) { return g.first == d; });
      if (group == delays_.end()) group = delays_.insert(delays_.end(), {d, 0u});
      group->second |= 1u << i;
    }
    for (const auto& [d, bits] : delays_) masks_.push_back(MaskOf(bits));
  }

  // What the controller gets at sample k: the measurement of k - delay
  // (of 0 while k < delay), each lane with its own delay. Seven normals are
  // drawn per sample.
  const LaneState& Measure(int k, const LaneState& truth) {
    const int slots = static_cast<int>(history_.size());
    LaneState& m = history_[static_cast<std::size_t>(k % slots)];
    for (int c = 0; c < kStateSize; ++c) m[c] = truth[c] + bias_[c] + noise_[c] * rng_.Normal();
    const auto seen = [&](int delay) -> const LaneState& {
      return history_[static_cast<std::size_t>((k < delay ? 0 : k - delay) % slots)];
    };
    if (delays_.size() == 1) return seen(delays_.front().first);
    mixed_ = seen(delays_.front().first);
    for (std::size_t g = 1; g < delays_.size(); ++g) {
      const LaneState& late = seen(delays_[g].first);
      for (int c = 0; c < kStateSize; ++c) mixed_[c] = IfElse(masks_[g], late[c], mixed_[c]);
    }
    return mixed_;
  }

 private:
  static VU SeedsOf(const LaneRunInputs* lanes, int n) {
    HWY_ALIGN std::uint64_t seeds[kMaxLanes];
    for (int i = 0; i < Width(); ++i) seeds[i] = lanes[i < n ? i : 0].seed;
    return hn::Load(DU(), seeds);
  }

  L noise_[kStateSize], bias_[kStateSize];
  LaneRandom rng_;
  std::vector<LaneState> history_;
  std::vector<std::pair<int, unsigned>> delays_;  // (delay, the lanes that have it as bits)
  std::vector<M> masks_;                          // the same lanes as masks
  LaneState mixed_;
};

// The measurement filter (docs/model.md §12), lane by lane.
class LaneFilter {
 public:
  LaneFilter(const LaneRunInputs* lanes, int n) {
    for (int c = 0; c < kStateSize; ++c) {
      a_[c] = Gather(n, [&](int i) { return lanes[i].lowpass_a[c]; });
      passes_[c] = a_[c] == L(1.0);
    }
  }
  const LaneState& Filter(const LaneState& h) {
    if (!started_) {
      y_ = h;
      started_ = true;
      return y_;
    }
    for (int c = 0; c < kStateSize; ++c) y_[c] = IfElse(passes_[c], h[c], LowpassStep(y_[c], h[c], a_[c]));
    return y_;
  }

 private:
  L a_[kStateSize];
  M passes_[kStateSize];
  LaneState y_;
  bool started_ = false;
};

// The motor's lag (docs/model.md §12), lane by lane. On the grid t_k = k Ts
// the RK4 stages sit at m h / 2 after the sample (m = 0 .. 2 substeps), so
// their decays exp(-m h / (2 tau)) are computed once.
class LaneActuator {
 public:
  LaneActuator(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n) : half_step_(0.5 * shared.Ts / shared.substeps) {
    const L tau = Gather(n, [&](int i) { return lanes[i].time_constant; });
    ideal_ = tau <= L(0.0);
    any_lag_ = BitsOf(NotOf(ideal_)) != 0;
    tau_ = IfElse(ideal_, L(1.0), tau);
    decay_per_sample_ = LagDecay(shared.Ts, tau_);
    if (any_lag_ && !shared.jittered) {
      for (int m = 0; m <= 2 * shared.substeps; ++m) stage_decay_.push_back(LagDecay(m * half_step_, tau_));
    }
  }

  // What the wheels receive dt after the sample, for the command u.
  L Received(const L& w, const L& u, const L& decay) const { return IfElse(ideal_, u, Lagged(w, u, decay)); }
  std::pair<L, L> At(const L& u1, const L& u2, double dt) const {
    if (!any_lag_) return {u1, u2};
    const L decay = stage_decay_.empty() ? LagDecay(dt, tau_)
                                         : stage_decay_[static_cast<std::size_t>(HalfStepsAfterSample(dt, half_step_))];
    return {Received(w1_, u1, decay), Received(w2_, u2, decay)};
  }
  void Advance(const L& u1, const L& u2) {
    if (!any_lag_) return;
    w1_ = Received(w1_, u1, decay_per_sample_);
    w2_ = Received(w2_, u2, decay_per_sample_);
  }
  void AdvanceOver(const L& u1, const L& u2, double h) {
    if (!any_lag_) return;
    const L decay = LagDecay(h, tau_);
    w1_ = Received(w1_, u1, decay);
    w2_ = Received(w2_, u2, decay);
  }

 private:
  double half_step_;
  M ideal_;
  bool any_lag_ = false;
  L tau_, decay_per_sample_;
  std::vector<L> stage_decay_;
  L w1_, w2_;
};

