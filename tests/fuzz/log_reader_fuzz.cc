// libFuzzer target: any bytes as an identification log. ReadLog must return a
// valid log or throw InputError.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "base/input_error.h"
#include "io/log_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/twbmr_fuzz_log_" + std::to_string(getpid()) + ".csv";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const twbmr::LogData log = twbmr::ReadLog(path);
    // What ReadLog promises: enough finite samples, time increasing, segments covering every row.
    if (log.size() < twbmr::kMinLogSamples) std::abort();
    for (int k = 0; k < log.size(); ++k) {
      if (!std::isfinite(log.alpha[k]) || !std::isfinite(log.T_L[k])) std::abort();
      if (k > 0 && !(log.t[k] > log.t[k - 1])) std::abort();
    }
    int next = 0;
    for (const auto& [first, last] : log.segments) {
      if (first != next || last <= first) std::abort();
      next = last;
    }
    if (next != log.size()) std::abort();
  } catch (const twbmr::InputError&) {
  }
  return 0;
}
