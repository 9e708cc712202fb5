// The closed loop of docs/model.md §5 for several runs at once, one per lane
// of the widest vector of doubles this file is compiled for. It is compiled
// once per instruction set (core/CMakeLists.txt), each into its own
// namespace TWBMR_LANE_NS; core/lanes.cc picks the one the processor runs.
//
// Every lane executes the same instructions whatever the other lanes hold,
// so a run's result does not depend on how many runs share its vector: one
// run alone is this code with one active lane.
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/lane_inputs.h"
#include "core/plant_model.h"
#include "core/rk4.h"
#include "core/run_metrics.h"

namespace twbmr {
namespace TWBMR_LANE_NS {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using HM = hn::Mask<D>;

// A vector of doubles, one run per lane, with the arithmetic of a double.
struct L {
  V v;
  L() : v(hn::Zero(D())) {}
  L(double x) : v(hn::Set(D(), x)) {}  // NOLINT: a constant in every lane
  explicit L(V x) : v(x) {}
};

// A mask of lanes (its own type, so that the lane operations are found beside it).
struct M {
  HM m;
};

inline L operator+(const L& a, const L& b) { return L(hn::Add(a.v, b.v)); }
inline L operator-(const L& a, const L& b) { return L(hn::Sub(a.v, b.v)); }
inline L operator*(const L& a, const L& b) { return L(hn::Mul(a.v, b.v)); }
inline L operator/(const L& a, const L& b) { return L(hn::Div(a.v, b.v)); }
inline L operator-(const L& a) { return L(hn::Neg(a.v)); }
inline M operator<(const L& a, const L& b) { return {hn::Lt(a.v, b.v)}; }
inline M operator>(const L& a, const L& b) { return {hn::Gt(a.v, b.v)}; }
inline M operator<=(const L& a, const L& b) { return {hn::Le(a.v, b.v)}; }
inline M operator>=(const L& a, const L& b) { return {hn::Ge(a.v, b.v)}; }
inline M operator==(const L& a, const L& b) { return {hn::Eq(a.v, b.v)}; }
inline M operator!=(const L& a, const L& b) { return {hn::Ne(a.v, b.v)}; }

// The lane operations of core/run_metrics.h.
inline L IfElse(const M& c, const L& a, const L& b) { return L(hn::IfThenElse(c.m, a.v, b.v)); }
inline L AbsOf(const L& x) { return L(hn::Abs(x.v)); }
inline L MaxOf(const L& a, const L& b) { return IfElse(a < b, b, a); }
inline M BothOf(const M& a, const M& b) { return {hn::And(a.m, b.m)}; }
inline M EitherOf(const M& a, const M& b) { return {hn::Or(a.m, b.m)}; }
inline M NotOf(const M& a) { return {hn::Not(a.m)}; }

// The vectorised functions, the same in every lane.
inline L sin(const L& x) { return L(hn::Sin(D(), x.v)); }
inline L cos(const L& x) { return L(hn::Cos(D(), x.v)); }
inline L exp(const L& x) { return L(hn::Exp(D(), x.v)); }
inline L log(const L& x) { return L(hn::Log(D(), x.v)); }
inline L atan(const L& x) { return L(hn::Atan(D(), x.v)); }
inline L sqrt(const L& x) { return L(hn::Sqrt(x.v)); }
inline M FiniteOf(const L& x) { return (x - x) == L(0.0); }

inline int Width() { return static_cast<int>(hn::Lanes(D())); }

// A lane's value.
double LaneOf(const L& x, int i) {
  HWY_ALIGN double out[kMaxLanes];
  hn::Store(x.v, D(), out);
  return out[i];
}
// The lanes of a mask as bits.
unsigned BitsOf(const M& m) {
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(D(), m.m, bits);
  return bits[0];
}
M MaskOf(unsigned bits) {
  HWY_ALIGN double in[kMaxLanes];
  for (int i = 0; i < Width(); ++i) in[i] = (bits >> i) & 1u ? 1.0 : 0.0;
  return {hn::Ne(hn::Load(D(), in), hn::Zero(D()))};
}
// Lane i of the vector is get(i) for the lanes given, lane 0's value for the rest.
template <class Get>
L Gather(int n, Get get) {
  HWY_ALIGN double in[kMaxLanes];
  for (int i = 0; i < Width(); ++i) in[i] = get(i < n ? i : 0);
  return L(hn::Load(D(), in));
}
void StoreTo(const L& x, double* out) {
  HWY_ALIGN double lanes[kMaxLanes];
  hn::Store(x.v, D(), lanes);
  for (int i = 0; i < Width(); ++i) out[i] = lanes[i];
}

// SplitMix64 (core/random.h) in every lane, each lane its own stream.
using DU = hn::RebindToUnsigned<D>;
using VU = hn::Vec<DU>;

// a * b modulo 2^64.
VU Mul64(const VU& a, const VU& b) {
#if HWY_TARGET == HWY_SCALAR
  return hn::Mul(a, b);
#else
  const hn::Repartition<std::uint32_t, DU> d32;
  const VU low = hn::MulEven(hn::BitCast(d32, a), hn::BitCast(d32, b));
  const VU cross = hn::Add(hn::MulEven(hn::BitCast(d32, hn::ShiftRight<32>(a)), hn::BitCast(d32, b)),
                           hn::MulEven(hn::BitCast(d32, a), hn::BitCast(d32, hn::ShiftRight<32>(b))));
  return hn::Add(low, hn::ShiftLeft<32>(cross));
#endif
}

class LaneRandom {
 public:
  explicit LaneRandom(const VU& seeds) : s_(seeds) {}
  VU Next() {
    const DU du;
    s_ = hn::Add(s_, hn::Set(du, 0x9E3779B97F4A7C15ull));
    VU z = s_;
    z = Mul64(hn::Xor(z, hn::ShiftRight<30>(z)), hn::Set(du, 0xBF58476D1CE4E5B9ull));
    z = Mul64(hn::Xor(z, hn::ShiftRight<27>(z)), hn::Set(du, 0x94D049BB133111EBull));
    return hn::Xor(z, hn::ShiftRight<31>(z));
  }
  // Uniform in [0, 1), 53 random bits.
  L Uniform() {
    const hn::RebindToSigned<D> di;
    return L(hn::ConvertTo(D(), hn::BitCast(di, hn::ShiftRight<11>(Next())))) * L(0x1.0p-53);
  }
  // Standard normal by Box-Muller (one of the pair).
  L Normal() {
    const L u1 = L(1.0) - Uniform();  // in (0, 1]
    const L u2 = Uniform();
    return sqrt(L(-2.0) * log(u1)) * cos(L(2.0 * M_PI) * u2);
  }

 private:
  VU s_;
};

struct LaneState {
  L x[kStateSize];
  L& operator[](int i) { return x[i]; }
  const L& operator[](int i) const { return x[i]; }
};
LaneState operator+(const LaneState& a, const LaneState& b) {
  LaneState s;
  for (int i = 0; i < kStateSize; ++i) s.x[i] = a.x[i] + b.x[i];
  return s;
}
LaneState operator*(const L& c, const LaneState& a) {
  LaneState s;
  for (int i = 0; i < kStateSize; ++i) s.x[i] = c * a.x[i];
  return s;
}

L Sign(const L& e) { return IfElse(e > L(0.0), L(1.0), IfElse(e < L(0.0), L(-1.0), L(0.0))); }
// std::clamp(v, lo, hi).
L Clamp(const L& v, const L& lo, const L& hi) { return IfElse(v < lo, lo, IfElse(hi < v, hi, v)); }
// The terminal terms of e (docs/model.md §3, §13): sig(e, r) = sign(e) |e|^r,
// |e|^r = exp(r ln |e|), and its slope r |e|^(r-1), which is r |e|^r / |e|
// where |e| >= eps and the lane's constant r eps^(r-1) below.
struct Terminal {
  L sig, slope;
};
Terminal TerminalTerms(const L& e, const L& r, const L& eps, const L& floor_slope) {
  const L a = AbsOf(e);
  const L power = IfElse(a > L(0.0), exp(r * log(a)), L(0.0));
  return {Sign(e) * power, IfElse(a < eps, floor_slope, r * power / a)};
}

// An angle wrapped to (-pi, pi].
L WrapAngle(const L& a) {
  const L two_pi(2.0 * M_PI);
  const L w(hn::NegMulAdd(hn::Round(hn::Div(a.v, two_pi.v)), two_pi.v, a.v));
  return IfElse(w <= L(-M_PI), w + two_pi, w);
}

struct Errors {
  L e_x, e_y, e_beta;
};
Errors TrackingErrors(const LaneState& s, const ReferenceSample& ref) {
  const L beta = s[kBeta];
  const L dx = L(ref.x_d) - s[kX], dy = L(ref.y_d) - s[kY];
  const L c = cos(beta), sn = sin(beta);
  return {c * dx + sn * dy, -sn * dx + c * dy, WrapAngle(L(ref.beta_d) - beta)};
}

struct Control {
  L u1, u2, T_L, T_R;
  Errors e;
  L V_r, beta_dot_r, S, S_beta;
  M singular;
};

// The wheel torques of (u1, u2), clamped where a lane has a limit, and the
// sums the plant then receives.
void ApplyTorques(const L& u1, const L& u2, const M& has_limit, const L& limit, Control* out) {
  const L T_L = L(0.5) * (u1 - u2), T_R = L(0.5) * (u1 + u2);
  const L cl = Clamp(T_L, -limit, limit), cr = Clamp(T_R, -limit, limit);
  out->T_L = IfElse(has_limit, cl, T_L);
  out->T_R = IfElse(has_limit, cr, T_R);
  out->u1 = IfElse(has_limit, cl + cr, u1);
  out->u2 = IfElse(has_limit, cr - cl, u2);
}

// The sampled hybrid controller (docs/model.md §3), lane by lane.
class LaneController {
 public:
  LaneController(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n) : Ts_(shared.Ts) {
    for (int p = 0; p < kNumPlantParams; ++p) PlantParamAt(nominal_, p) = L(shared.nominal[p]);
    for (int g = 0; g < kNumGains; ++g) k_[g] = Gather(n, [&](int i) { return lanes[i].gains[g]; });
    r1_ = Gather(n, [&](int i) { return lanes[i].r1; });
    r2_ = Gather(n, [&](int i) { return lanes[i].r2; });
    c2_ = Gather(n, [&](int i) { return lanes[i].c2; });
    c4_ = Gather(n, [&](int i) { return lanes[i].c4; });
    eps_ = Gather(n, [&](int i) { return lanes[i].eps; });
    floor_slope1_ = r1_ * exp((r1_ - L(1.0)) * log(eps_));
    floor_slope2_ = r2_ * exp((r2_ - L(1.0)) * log(eps_));
    const L phi = Gather(n, [&](int i) { return lanes[i].boundary_layer; });
    layered_ = phi > L(0.0);
    phi_ = IfElse(layered_, phi, L(1.0));
    has_limit_ = Gather(n, [&](int i) { return lanes[i].has_limit ? 1.0 : 0.0; }) != L(0.0);
    limit_ = Gather(n, [&](int i) { return lanes[i].has_limit ? lanes[i].torque_limit : 0.0; });
  }

  const M& has_limit() const { return has_limit_; }
  const L& limit() const { return limit_; }

  Control Step(const LaneState& s, const ReferenceSample& ref) {
    enum { kx, kbeta, c1, c2, c3, c4, c5, k1, k2, k3, k4, gamma, zeta };
    const L v = s[kV], beta_dot = s[kBetaDot];
    Control out;
    out.e = TrackingErrors(s, ref);
    const L& e_x = out.e.e_x;
    const L& e_y = out.e.e_y;
    const L& e_beta = out.e.e_beta;

    // Backstepping kinematic law (eq. 40, corrected).
    const L Vd(ref.V_d);
    if (ref.V_d == 0 && ref.V_d_dot == 0) {
      // Standing still: the terms in V_d vanish (and so does atan(e_y V_d)).
      out.V_r = k_[kx] * e_x + beta_dot * e_y;
      out.beta_dot_r = L(ref.beta_dot_d) + k_[kbeta] * e_beta;
    } else {
      out.V_r = k_[kx] * e_x + beta_dot * e_y + Vd * cos(e_beta);
      out.beta_dot_r = L(ref.beta_dot_d) +
                       (L(ref.V_d_dot) * e_y + Vd * Vd * sin(e_beta) - Vd * beta_dot * e_x) /
                           (L(1.0) + (e_y * Vd) * (e_y * Vd)) +
                       k_[kbeta] * (e_beta + atan(e_y * Vd));
    }

    // Backward differences over one sample; zero at the first sample.
    const L Ts(Ts_);
    const L V_r_dot = has_prev_ ? (out.V_r - V_r_prev_) / Ts : L(0.0);
    const L beta_ddot_r = has_prev_ ? (out.beta_dot_r - beta_dot_r_prev_) / Ts : L(0.0);

    const AffineDynamics<L> a = ComputeAffineDynamics(nominal_, s);

    // Two-layer fast terminal sliding surface (eqs. 45-46) and the law for u1 (eq. 47).
    const L e_alpha = -s[kAlpha], e_alpha_dot = -s[kAlphaDot];
    const L e_x1_dot = out.V_r - v;
    const Terminal tx = TerminalTerms(e_x1_, r1_, eps_, floor_slope1_), ta = TerminalTerms(e_alpha, r2_, eps_, floor_slope2_);
    const L S_x = e_x1_dot + k_[c1] * e_x1_ + c2_ * tx.sig;
    const L S_alpha = e_alpha_dot + k_[c3] * e_alpha + c4_ * ta.sig;
    out.S = k_[zeta] * S_alpha + k_[gamma] * S_x;
    const L den = k_[zeta] * a.g1 + k_[gamma] * a.g2;
    out.singular = AbsOf(den) < L(1e-12);
    const L u1 = (k_[zeta] * (-a.f1 + k_[c3] * e_alpha_dot + c4_ * ta.slope * e_alpha_dot) +
                  k_[gamma] * (V_r_dot - a.f2 + k_[c1] * e_x1_dot + c2_ * tx.slope * e_x1_dot) +
                  k_[k1] * Switch(out.S) + k_[k2] * out.S) /
                 den;

    // Conventional SMC for the heading (eqs. 52-56).
    const L e_beta1_dot = out.beta_dot_r - beta_dot;
    out.S_beta = e_beta1_dot + k_[c5] * e_beta1_;
    const L u2 =
        (beta_ddot_r - a.f3 + k_[c5] * e_beta1_dot + k_[k3] * Switch(out.S_beta) + k_[k4] * out.S_beta) / a.g3;

    ApplyTorques(IfElse(out.singular, L(std::nan("")), u1), u2, has_limit_, limit_, &out);

    // Forward Euler on the controller's integral states, after the torques.
    e_x1_ = e_x1_ + Ts * e_x1_dot;
    e_beta1_ = e_beta1_ + Ts * e_beta1_dot;
    V_r_prev_ = out.V_r;
    beta_dot_r_prev_ = out.beta_dot_r;
    has_prev_ = true;
    return out;
  }

 private:
  // sgn(s), or its boundary-layer saturation where the lane has one.
  L Switch(const L& s) const { return IfElse(layered_, Clamp(s / phi_, L(-1.0), L(1.0)), Sign(s)); }

  double Ts_;
  PlantParamsT<L> nominal_;
  L k_[kNumGains];
  L r1_, r2_, c2_, c4_, eps_, floor_slope1_, floor_slope2_, phi_, limit_;
  M layered_, has_limit_;
  L e_x1_, e_beta1_, V_r_prev_, beta_dot_r_prev_;
  bool has_prev_ = false;
};

// Bias, noise and delay of the sensors (docs/model.md §10), lane by lane.
class LaneSensors {
 public:
  LaneSensors(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n)
      : delay_(shared.delay), rng_(SeedsOf(lanes, n)), history_(static_cast<std::size_t>(shared.delay + 1)) {
    for (int c = 0; c < kStateSize; ++c) {
      noise_[c] = Gather(n, [&](int i) { return lanes[i].noise[c]; });
      bias_[c] = Gather(n, [&](int i) { return lanes[i].bias[c]; });
    }
  }

  // What the controller gets at sample k: the measurement of k - delay
  // (of 0 while k < delay). Seven normals are drawn per sample.
  const LaneState& Measure(int k, const LaneState& truth) {
    const int slots = static_cast<int>(history_.size());
    LaneState& m = history_[static_cast<std::size_t>(k % slots)];
    for (int c = 0; c < kStateSize; ++c) m[c] = truth[c] + bias_[c] + noise_[c] * rng_.Normal();
    const int seen = k < delay_ ? 0 : k - delay_;
    return history_[static_cast<std::size_t>(seen % slots)];
  }

 private:
  static VU SeedsOf(const LaneRunInputs* lanes, int n) {
    HWY_ALIGN std::uint64_t seeds[kMaxLanes];
    for (int i = 0; i < Width(); ++i) seeds[i] = lanes[i < n ? i : 0].seed;
    return hn::Load(DU(), seeds);
  }

  int delay_;
  L noise_[kStateSize], bias_[kStateSize];
  LaneRandom rng_;
  std::vector<LaneState> history_;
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
    for (int c = 0; c < kStateSize; ++c) y_[c] = IfElse(passes_[c], h[c], y_[c] + a_[c] * (h[c] - y_[c]));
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
    decay_per_sample_ = exp(L(-shared.Ts) / tau_);
    if (any_lag_ && !shared.jittered) {
      for (int m = 0; m <= 2 * shared.substeps; ++m) stage_decay_.push_back(exp(L(-(m * half_step_)) / tau_));
    }
  }

  // What the wheels receive dt after the sample, for the command u.
  L Received(const L& w, const L& u, const L& decay) const { return IfElse(ideal_, u, u + (w - u) * decay); }
  std::pair<L, L> At(const L& u1, const L& u2, double dt) const {
    if (!any_lag_) return {u1, u2};
    const L decay = stage_decay_.empty() ? exp(L(-dt) / tau_)
                                         : stage_decay_[static_cast<std::size_t>(std::lround(dt / half_step_))];
    return {Received(w1_, u1, decay), Received(w2_, u2, decay)};
  }
  void Advance(const L& u1, const L& u2) {
    if (!any_lag_) return;
    w1_ = Received(w1_, u1, decay_per_sample_);
    w2_ = Received(w2_, u2, decay_per_sample_);
  }
  void AdvanceOver(const L& u1, const L& u2, double h) {
    if (!any_lag_) return;
    const L decay = exp(L(-h) / tau_);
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

class Progress final : public LaneProgress {
 public:
  explicit Progress(const MetricsObserverT<L, M>* observer) : observer_(observer) {}
  MetricSums Sums(int lane) const override {
    const MetricSumsT<L>& s = observer_->sums();
    MetricSums out;
    for (int i = 0; i < kNumSignals; ++i) {
      out.iae[i] = LaneOf(s.iae[i], lane);
      out.ise[i] = LaneOf(s.ise[i], lane);
      out.itae[i] = LaneOf(s.itae[i], lane);
      out.settle[i] = LaneOf(s.settle[i], lane);
    }
    out.overshoot_alpha = LaneOf(s.overshoot_alpha, lane);
    out.max_abs_alpha = LaneOf(s.max_abs_alpha, lane);
    out.effort = LaneOf(s.effort, lane);
    out.peak_torque = LaneOf(s.peak_torque, lane);
    out.chatter_u1 = LaneOf(s.chatter_u1, lane);
    out.chatter_u2 = LaneOf(s.chatter_u2, lane);
    out.late_u1 = LaneOf(s.late_u1, lane);
    out.late_u2 = LaneOf(s.late_u2, lane);
    out.rows = LaneOf(s.rows, lane);
    out.saturated = LaneOf(s.saturated, lane);
    out.t_end = LaneOf(s.t_end, lane);
    return out;
  }

 private:
  const MetricsObserverT<L, M>* observer_;
};

void FillRows(int k, double t, unsigned active, const ReferenceSample& ref, const LaneState& s, const LaneState* seen,
              const Control& c, LaneRows* rows) {
  rows->k = k;
  rows->t = t;
  rows->active = active;
  rows->ref = ref;
  for (int i = 0; i < kStateSize; ++i) {
    StoreTo(s[i], rows->s[i]);
    if (seen) StoreTo((*seen)[i], rows->seen[i]);
  }
  StoreTo(c.u1, rows->u1);
  StoreTo(c.u2, rows->u2);
  StoreTo(c.T_L, rows->T_L);
  StoreTo(c.T_R, rows->T_R);
  StoreTo(c.e.e_x, rows->e_x);
  StoreTo(c.e.e_y, rows->e_y);
  StoreTo(c.e.e_beta, rows->e_beta);
  StoreTo(c.V_r, rows->V_r);
  StoreTo(c.beta_dot_r, rows->beta_dot_r);
  StoreTo(c.S, rows->S);
  StoreTo(c.S_beta, rows->S_beta);
  StoreTo(IfElse(c.singular, L(1.0), L(0.0)), rows->singular);
}

// How a lane that stops at this row ended, failures first.
Outcome FailureOf(unsigned bit, unsigned non_finite_state, unsigned fell, unsigned singular, unsigned non_finite_u) {
  if (non_finite_state & bit) return Outcome::kNonFinite;
  if (fell & bit) return Outcome::kFell;
  if (singular & bit) return Outcome::kSingular;
  if (non_finite_u & bit) return Outcome::kNonFinite;
  return Outcome::kCompleted;
}

}  // namespace

int LaneWidth() { return Width(); }

void RunLanes(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n, LaneTimeline& timeline,
              LaneSink* sink, LaneResult* out) {
  PlantParamsT<L> plant;
  for (int p = 0; p < kNumPlantParams; ++p) PlantParamAt(plant, p) = Gather(n, [&](int i) { return lanes[i].plant[p]; });
  LaneState s;
  for (int c = 0; c < kStateSize; ++c) s[c] = Gather(n, [&](int i) { return lanes[i].initial[c]; });
  LaneController controller(shared, lanes, n);
  std::vector<LaneSensors> sensors;
  if (shared.sensors) sensors.emplace_back(shared, lanes, n);
  std::vector<LaneFilter> filter;
  if (shared.filter) filter.emplace_back(lanes, n);
  LaneActuator actuator(shared, lanes, n);
  MetricsObserverT<L, M> observer(shared.duration, shared.Ts, shared.bands, controller.limit(), controller.has_limit());
  const Progress progress(&observer);
  LaneRows rows;

  const unsigned all = n >= 32 ? ~0u : (1u << n) - 1;
  unsigned active = all;
  M active_mask = MaskOf(active);
  for (int i = 0; i < n; ++i) out[i] = LaneResult{};
  const double Ts = shared.Ts;
  const double h = Ts / shared.substeps;
  double offset = 0;  // t_k - k Ts
  for (int k = 0; k < shared.samples; ++k) {
    if (k % 256 == 255) timeline.CheckInterrupt();
    const double t = k * Ts + offset;
    const ReferenceSample ref = timeline.Reference(t);
    Control c;
    const LaneState* seen = nullptr;
    if (!sensors.empty() || !filter.empty()) {
      // What the controller is handed (late and noisy, or the truth), then filtered.
      const LaneState& handed = sensors.empty() ? s : sensors.front().Measure(k, s);
      if (!sensors.empty()) seen = &handed;
      c = controller.Step(filter.empty() ? handed : filter.front().Filter(handed), ref);
      // The row's errors are the robot's true ones; the controller's were of what it saw.
      c.e = TrackingErrors(s, ref);
    } else {
      c = controller.Step(s, ref);
    }
    if (shared.excited) {
      ApplyTorques(c.u1 + L(timeline.ExcitationU1(t)), c.u2 + L(timeline.ExcitationU2(t)), controller.has_limit(),
                   controller.limit(), &c);
    }
    M finite_state = FiniteOf(s[0]);
    for (int i = 1; i < kStateSize; ++i) finite_state = BothOf(finite_state, FiniteOf(s[i]));
    const M fell_mask = AbsOf(s[kAlpha]) >= L(M_PI / 2);
    const M finite_u = BothOf(FiniteOf(c.u1), FiniteOf(c.u2));
    // The lanes' masks are read one by one only when some lane fails here.
    const bool any_failure = BitsOf(EitherOf(EitherOf(NotOf(finite_state), fell_mask),
                                             EitherOf(c.singular, NotOf(finite_u)))) & active;
    const unsigned non_finite_state = any_failure ? BitsOf(NotOf(finite_state)) & active : 0u;
    const unsigned fell = any_failure ? BitsOf(fell_mask) & active : 0u;
    const unsigned singular = any_failure ? BitsOf(c.singular) & active : 0u;
    const unsigned non_finite_u = any_failure ? BitsOf(NotOf(finite_u)) & active : 0u;
    if (shared.metrics) {
      const L z[kNumSignals] = {c.e.e_x, c.e.e_y, c.e.e_beta, s[kAlpha], s[kV] - L(ref.V_d)};
      observer.Observe(t, z, s[kAlpha], c.u1, c.u2, c.T_L, c.T_R, active_mask);
    }
    unsigned stop = 0;
    if (sink && shared.row_stride > 0 && k % shared.row_stride == 0) {
      FillRows(k, t, active, ref, s, seen, c, &rows);
      stop = sink->OnRow(rows, progress) & active;
    }
    const unsigned failed = non_finite_state | fell | singular | non_finite_u;
    const unsigned ending = failed | stop | (k + 1 == shared.samples ? active : 0u);
    for (int i = 0; i < n; ++i) {
      const unsigned bit = 1u << i;
      if (!(ending & bit)) continue;
      out[i].summary.rows = k + 1;
      out[i].summary.t_end = t;
      out[i].summary.outcome = (failed & bit)  ? FailureOf(bit, non_finite_state, fell, singular, non_finite_u)
                               : (stop & bit) ? Outcome::kStopped
                                              : Outcome::kCompleted;
    }
    if (ending) {
      active &= ~ending;
      active_mask = MaskOf(active);
    }
    if (!active) break;

    const double t_k = t;
    const int channel = shared.disturbance_channel;
    const auto inputs = [&](double tau) {
      const L dist(timeline.Disturbance(tau));
      const auto [w1, w2] = actuator.At(c.u1, c.u2, tau - t_k);
      return std::pair<L, L>{channel == 0 ? w1 + dist : w1, channel == 1 ? w2 + dist : w2};
    };
    if (shared.jittered) {
      offset = timeline.NextOffset();
      const double period = (k + 1) * Ts + offset - t;
      const double hj = period / shared.substeps;
      for (int j = 0; j < shared.substeps; ++j) s = Rk4Step(plant, s, t + j * hj, hj, inputs);
      actuator.AdvanceOver(c.u1, c.u2, period);
      continue;
    }
    for (int j = 0; j < shared.substeps; ++j) s = Rk4Step(plant, s, t + j * h, h, inputs);
    actuator.Advance(c.u1, c.u2);
  }
  if (shared.metrics) {
    for (int i = 0; i < n; ++i) out[i].sums = progress.Sums(i);
  }
}

}  // namespace TWBMR_LANE_NS
}  // namespace twbmr
