#include "batch/run_codec.h"

#include <cstring>
#include <stdexcept>

namespace twbmr {

void EncodeMetrics(const RunMetrics& m, double* out) {
  *out++ = static_cast<double>(static_cast<int>(m.outcome));
  *out++ = m.duration;
  ForEachMetric(m, [&](const double& v) { *out++ = v; });
}

RunMetrics DecodeMetrics(const double* in) {
  RunMetrics m;
  m.outcome = static_cast<Outcome>(static_cast<int>(in[0]));
  m.duration = in[1];
  in += 2;
  ForEachMetric(m, [&](double& v) { v = *in++; });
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
