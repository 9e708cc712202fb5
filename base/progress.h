// A progress line on stderr for long commands (tune's stages, poles' grid,
// identify's iterations): done/total, the best value so far when there is
// one, elapsed time and an estimate of the rest. At most twice a second,
// from whichever thread counts.
#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <string>

namespace twbmr {

class ProgressLine {
 public:
  // what: "stage 1/4 balancing"; unit: "evaluations". Disabled: silent.
  ProgressLine(bool enabled, std::string what, std::string unit, long total);

  // One more done; best (when finite) is shown as the best so far.
  void Count(double best = std::numeric_limits<double>::infinity());
  // n more done at once.
  void Add(long n);
  // Ends the line with the count and the time taken.
  void Finish();

 private:
  double Elapsed() const;
  void Report(long done, double best);

  bool enabled_;
  std::string what_, unit_;
  long total_;
  std::chrono::steady_clock::time_point t0_;
  std::atomic<long> done_{0};
  std::mutex mu_;
  double best_ = std::numeric_limits<double>::infinity();
  double last_print_ = -1;
};

}  // namespace twbmr
