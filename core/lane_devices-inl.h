// The sensors (docs/model.md §10), the measurement filter and the motor's
// lag (§12), the motor on its battery, the gearbox's friction and the wheel
// encoders (§13), lane by lane (core/lane_kernel.cc includes it inside the
// namespace of one instruction set, after core/lane_vector-inl.h). Included
// once, by lane_kernel.cc only.

// Each wheel's motor shaft speed in state x (docs/model.md §13).
std::pair<L, L> WheelSpeedsOf(const LaneState& x, const L& R, const L& D) {
  return WheelSpeeds(x[kV], x[kAlphaDot], x[kBetaDot], R, D);
}

// The clamp of core/actuator.h for lane vectors.
L ClampTorque(const L& x, const L& lo, const L& hi) { return IfElse(x < lo, lo, IfElse(x > hi, hi, x)); }
L tanh(const L& x) { return L(hn::Tanh(D(), x.v)); }

// The motor on its battery and the gearbox's friction (docs/model.md §13),
// lane by lane: from the lagged torques w1, w2 to the sums the plant gets.
// Lanes with neither receive w1, w2 unchanged.
class LaneWheels {
 public:
  LaneWheels(const LaneRunInputs* lanes, int n, const PlantParamsT<L>& plant) : R_(plant.R), D_(plant.D) {
    motor_ = MaskOf(Bits(lanes, n, [](const LaneRunInputs& in) { return in.motor; }));
    voltage_ = MaskOf(Bits(lanes, n, [](const LaneRunInputs& in) { return in.voltage_drive; }));
    const unsigned rubbing = Bits(lanes, n, [](const LaneRunInputs& in) { return in.coulomb > 0; });
    any_friction_ = rubbing != 0;
    changed_ = EitherOf(motor_, MaskOf(rubbing));
    stall_ = Gather(n, [&](int i) { return lanes[i].stall_torque; });
    slope_ = stall_ / Gather(n, [&](int i) { return lanes[i].no_load_speed; });
    coulomb_ = Gather(n, [&](int i) { return lanes[i].coulomb; });
    smoothing_ = Gather(n, [&](int i) { return lanes[i].smoothing; });
  }

  // Each wheel's torque asked, w_L = (w1 - w2) / 2 and w_R = (w1 + w2) / 2.
  static std::pair<L, L> Asked(const L& w1, const L& w2) { return {(w1 - w2) / L(2.0), (w1 + w2) / L(2.0)}; }

  // The torques each wheel gets in state x: {tau_L, tau_R}.
  std::pair<L, L> PerWheel(const L& w1, const L& w2, const LaneState& x) const {
    const auto [asked_L, asked_R] = Asked(w1, w2);
    const auto [omega_L, omega_R] = WheelSpeedsOf(x, R_, D_);
    L tau_L = Motor(asked_L, omega_L), tau_R = Motor(asked_R, omega_R);
    if (any_friction_) {
      tau_L = tau_L - CoulombFriction(omega_L, coulomb_, smoothing_);
      tau_R = tau_R - CoulombFriction(omega_R, coulomb_, smoothing_);
    }
    return {IfElse(changed_, tau_L, asked_L), IfElse(changed_, tau_R, asked_R)};
  }

  // The sums u1 = tau_L + tau_R, u2 = tau_R - tau_L the plant gets in x.
  std::pair<L, L> Received(const L& w1, const L& w2, const LaneState& x) const {
    const auto [tau_L, tau_R] = PerWheel(w1, w2, x);
    return {IfElse(changed_, tau_L + tau_R, w1), IfElse(changed_, tau_R - tau_L, w2)};
  }

  // The lanes whose motor cannot give a wheel the torque asked: its
  // current loop or its duty has run out of the battery's voltage.
  M AtVoltageLimit(const L& w1, const L& w2, const LaneState& x) const {
    const auto [asked_L, asked_R] = Asked(w1, w2);
    const auto [omega_L, omega_R] = WheelSpeedsOf(x, R_, D_);
    const auto beyond = [&](const L& w, const L& omega) {
      const L back_emf = slope_ * omega;
      const M current = EitherOf(w < -stall_ - back_emf, w > stall_ - back_emf);
      return EitherOf(BothOf(voltage_, AbsOf(w) > stall_), BothOf(NotOf(voltage_), current));
    };
    return BothOf(motor_, EitherOf(beyond(asked_L, omega_L), beyond(asked_R, omega_R)));
  }

 private:
  template <class Has>
  static unsigned Bits(const LaneRunInputs* lanes, int n, Has has) {
    unsigned bits = 0;
    for (int i = 0; i < Width(); ++i) bits |= has(lanes[i < n ? i : 0]) ? 1u << i : 0u;
    return bits;
  }
  L Motor(const L& w, const L& omega) const {
    return IfElse(motor_, IfElse(voltage_, VoltageDriveTorque(w, omega, stall_, slope_),
                                 CurrentDriveTorque(w, omega, stall_, slope_)),
                  w);
  }

  L R_, D_;
  M motor_, voltage_, changed_;
  bool any_friction_ = false;
  L stall_, slope_, coulomb_, smoothing_;
};

// The wheel encoders (docs/model.md §13), lane by lane: each wheel's angle
// relative to the body, integrated by the plant's RK4 from the stage
// states, read as whole counts at every sample and differenced into v and
// beta_dot as firmware does.
class LaneEncoders {
 public:
  LaneEncoders(const LaneRunInputs* lanes, int n, const PlantParamsT<L>& plant, double Ts)
      : R_(plant.R), D_(plant.D), Ts_(Ts) {
    const L counts = Gather(n, [&](int i) { return lanes[i].encoder_counts; });
    has_ = counts > L(0.0);
    counts_ = IfElse(has_, counts, L(1.0));
  }

  // RK4's stage m of a step (core/rk4.h): the weighted sum of the speeds.
  void Stage(const LaneState& x, int m) {
    const auto [omega_L, omega_R] = WheelSpeedsOf(x, R_, D_);
    if (m == 0) {
      sum_L_ = omega_L;
      sum_R_ = omega_R;
      return;
    }
    sum_L_ = sum_L_ + L(kRk4Weights[m]) * omega_L;
    sum_R_ = sum_R_ + L(kRk4Weights[m]) * omega_R;
  }
  // The step of length h the stages belonged to.
  void Step(double h) {
    theta_L_ = theta_L_ + L(h / 6.0) * sum_L_;
    theta_R_ = theta_R_ + L(h / 6.0) * sum_R_;
  }

  // The counts at sample k and the wheel speeds they give.
  void Read(int k) {
    const L n_L = CountOf(theta_L_), n_R = CountOf(theta_R_);
    if (k > 0) {
      d_L_ = SpeedOf(n_L - n_L_);
      d_R_ = SpeedOf(n_R - n_R_);
    }
    n_L_ = n_L;
    n_R_ = n_R;
  }

  // A measurement's v and beta_dot from this sample's counts and its own
  // pitch rate (with its noise and bias), in the lanes with encoders.
  void Replace(LaneState* m) const {
    const L v = R_ * ((d_L_ + d_R_) / L(2.0) + (*m)[kAlphaDot]);
    const L beta_dot = R_ * (d_R_ - d_L_) / D_;
    (*m)[kV] = IfElse(has_, v, (*m)[kV]);
    (*m)[kBetaDot] = IfElse(has_, beta_dot, (*m)[kBetaDot]);
  }

 private:
  L CountOf(const L& theta) const { return L(hn::Floor((theta * counts_ / L(2 * M_PI)).v)); }
  L SpeedOf(const L& counts) const { return counts * L(2 * M_PI) / (counts_ * L(Ts_)); }

  L R_, D_;
  double Ts_;
  M has_;
  L counts_;
  L sum_L_, sum_R_, theta_L_, theta_R_;
  L n_L_, n_R_, d_L_, d_R_;
};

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
  // drawn per sample; where the lanes have encoders, v and beta_dot are
  // what the firmware computes from their counts.
  const LaneState& Measure(int k, const LaneState& truth, const LaneEncoders* encoders) {
    const int slots = static_cast<int>(history_.size());
    LaneState& m = history_[static_cast<std::size_t>(k % slots)];
    for (int c = 0; c < kStateSize; ++c) m[c] = truth[c] + bias_[c] + noise_[c] * rng_.Normal();
    if (encoders) encoders->Replace(&m);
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
    ideal_ = tau <= L(kIdealLag);
    any_lag_ = BitsOf(NotOf(ideal_)) != 0;
    tau_ = IfElse(ideal_, L(1.0), tau);
    decay_per_sample_ = LagDecay(shared.Ts, tau_);
    if (any_lag_ && !shared.jittered) {
      for (int m = 0; m <= 2 * shared.substeps; ++m) stage_decay_.push_back(LagDecay(m * half_step_, tau_));
    }
  }

  bool lags() const { return any_lag_; }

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

