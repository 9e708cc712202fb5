// The lanes' vector type and operations (core/lane_kernel.cc includes it
// inside the namespace of one instruction set): a vector of doubles with the
// arithmetic of a double, its masks, the vectorised functions every lane
// count shares, the sensors' SplitMix64 stream and the terminal terms.
// Included once, by lane_kernel.cc only.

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
// The terminal terms of e (docs/model.md §3, §14): sig(e, r) = sign(e) |e|^r,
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

