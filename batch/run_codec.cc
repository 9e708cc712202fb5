#include "batch/run_codec.h"

#include <cstring>
#include <stdexcept>

namespace twbmr {

void EncodeMetrics(const RunMetrics& m, double* out) {
  *out++ = static_cast<double>(static_cast<int>(m.outcome));
  *out++ = m.duration;
  *out++ = m.t_end;
  for (const SignalMetrics& s : m.signal) {
    *out++ = s.iae;
    *out++ = s.ise;
    *out++ = s.itae;
    *out++ = s.settle;
  }
  for (double v : {m.settle_all, m.overshoot_alpha, m.max_abs_alpha, m.effort, m.peak_torque, m.chatter_u1, m.chatter_u2,
                   m.chatter_u1_late, m.chatter_u2_late, m.chatter_TL_late, m.chatter_TR_late, m.saturation}) {
    *out++ = v;
  }
}

RunMetrics DecodeMetrics(const double* in) {
  RunMetrics m;
  m.outcome = static_cast<Outcome>(static_cast<int>(in[0]));
  m.duration = in[1];
  m.t_end = in[2];
  in += 3;
  for (SignalMetrics& s : m.signal) {
    s.iae = *in++;
    s.ise = *in++;
    s.itae = *in++;
    s.settle = *in++;
  }
  for (double* v : {&m.settle_all, &m.overshoot_alpha, &m.max_abs_alpha, &m.effort, &m.peak_torque, &m.chatter_u1, &m.chatter_u2,
                    &m.chatter_u1_late, &m.chatter_u2_late, &m.chatter_TL_late, &m.chatter_TR_late, &m.saturation}) {
    *v = *in++;
  }
  return m;
}

void EncodeTracePair(const std::vector<float>& a, const std::vector<float>& b, int max_rows, double* out) {
  if (a.size() != b.size() || a.size() > static_cast<std::size_t>(max_rows)) {
    throw std::logic_error("EncodeTracePair: traces longer than the row or of different lengths");
  }
  out[0] = static_cast<double>(a.size());
  static_assert(sizeof(double) == 2 * sizeof(float), "two floats fill a double");
  for (std::size_t i = 0; i < a.size(); ++i) {
    char* slot = reinterpret_cast<char*>(out + 1 + i);
    std::memcpy(slot, &a[i], sizeof(float));
    std::memcpy(slot + sizeof(float), &b[i], sizeof(float));
  }
}

void DecodeTracePair(const double* in, std::vector<float>* a, std::vector<float>* b) {
  const std::size_t n = static_cast<std::size_t>(in[0]);
  a->resize(n);
  b->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const char* slot = reinterpret_cast<const char*>(in + 1 + i);
    std::memcpy(&(*a)[i], slot, sizeof(float));
    std::memcpy(&(*b)[i], slot + sizeof(float), sizeof(float));
  }
}

}  // namespace twbmr
