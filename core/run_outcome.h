// How a run ended, and what it covered (docs/model.md §5).
#pragma once

#include <cstdint>

namespace twbmr {

enum class Outcome : std::uint8_t {
  kCompleted,  // reached the scenario's duration
  kFell,       // |alpha| >= pi/2
  kNonFinite,  // a state or a control was not finite
  kSingular,   // |zeta g1 + gamma g2| < 1e-12
  kStopped,    // the sink asked to stop (e.g. a pruned evaluation)
};

const char* OutcomeName(Outcome o);

// The robot fell or the run broke down; a stopped run has not failed.
inline bool Failed(Outcome o) { return o == Outcome::kFell || o == Outcome::kNonFinite || o == Outcome::kSingular; }

struct RunSummary {
  Outcome outcome = Outcome::kCompleted;
  int rows = 0;       // rows emitted
  double t_end = 0;   // time of the last row
};

}  // namespace twbmr
