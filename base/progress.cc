#include "base/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace twbmr {

ProgressLine::ProgressLine(bool enabled, std::string what, std::string unit, long total)
    : enabled_(enabled), what_(std::move(what)), unit_(std::move(unit)), total_(total),
      t0_(std::chrono::steady_clock::now()) {}

double ProgressLine::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void ProgressLine::Count(double best) { Report(++done_, best); }

void ProgressLine::Add(long n) { Report(done_ += n, std::numeric_limits<double>::infinity()); }

void ProgressLine::Report(long done, double best) {
  if (!enabled_) return;
  std::unique_lock<std::mutex> lock(mu_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  if (best < best_) best_ = best;
  const double t = Elapsed();
  if (t - last_print_ < 0.5) return;
  last_print_ = t;
  const double eta = std::max(0.0, t * (static_cast<double>(total_) / static_cast<double>(done) - 1.0));
  char best_text[64] = "";
  if (std::isfinite(best_)) std::snprintf(best_text, sizeof best_text, ", best %.6g", best_);
  std::fprintf(stderr, "\r%s: %ld/%ld %s%s, %.1f s elapsed, ETA %.0f s   ", what_.c_str(), done, total_, unit_.c_str(),
               best_text, t, eta);
  std::fflush(stderr);
}

void ProgressLine::Finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%s: %ld %s in %.1f s%30s\n", what_.c_str(), done_.load(), unit_.c_str(), Elapsed(), "");
  std::fflush(stderr);
}

}  // namespace twbmr
