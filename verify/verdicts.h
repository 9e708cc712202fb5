// What a Monte-Carlo verification concludes of each requirement of its
// criteria, per scenario: a requirement asked with probability p is met when
// the Wilson 95 % interval of the fraction of samples meeting it lies at or
// above p, not met when it lies below p, and undecided when it straddles p
// (more samples would tell). A requirement asked of every sample (p = 1) is
// met when every sample meets it. A sample that fell meets no requirement.
#pragma once

#include <string>
#include <vector>

#include "objectives/cost.h"
#include "verify/robustness.h"

namespace twbmr {

enum class Verdict { kMet, kNotMet, kUndecided };

// "met", "NOT met" or "undecided: raise --samples".
const char* VerdictText(Verdict v);

struct RequirementVerdict {
  std::string scenario;
  Requirement requirement;
  int met = 0, samples = 0;
  double low = 0, high = 0;  // the Wilson 95 % interval of met / samples
  Verdict verdict = Verdict::kUndecided;
};

// Whether one run meets one requirement.
bool MeetsRequirement(const RunMetrics& m, const Requirement& q);

// Every requirement of `criteria` in every scenario's runs.
std::vector<RequirementVerdict> JudgeRequirements(const CostSpec& criteria, const std::vector<ScenarioRobustness>& results);

// The exit status of a verification (docs/robot.md): 0 when every
// requirement is met, 1 when any is not met, 3 when none is unmet but some
// are undecided.
int VerdictStatus(const std::vector<RequirementVerdict>& verdicts);

}  // namespace twbmr
