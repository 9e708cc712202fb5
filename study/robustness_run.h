// Monte-Carlo verification of a gain set over a job's uncertain plants (twbmr
// robustness): the samples bounded by the memory they keep, the plant seed
// (the job's, or the one given) drawn from verification's own stream, the
// summary printed, the files written by rank 0, and the verdict as the exit
// status: 0 met, 1 not met, 3 undecided.
#pragma once

#include <string>

namespace twbmr {

struct RobustnessSpec {
  std::string job, gains, out, identified;
  int samples = 0;   // 0: the job's uncertainty.samples
  std::string seed;  // empty: the job's uncertainty.seed
  int threads = 0;
  bool quiet = false;
};

int VerifyRobustness(const RobustnessSpec& spec);

}  // namespace twbmr
