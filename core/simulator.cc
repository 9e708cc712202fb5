#include "core/simulator.h"

namespace twbmr {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted: return "completed";
    case Outcome::kFell: return "fell";
    case Outcome::kNonFinite: return "non_finite";
    case Outcome::kSingular: return "singular";
    case Outcome::kStopped: return "stopped";
  }
  return "unknown";
}

}  // namespace twbmr
