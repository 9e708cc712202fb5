#include "verify/verdicts.h"

#include <algorithm>

#include "base/statistics.h"
#include "objectives/metrics.h"

namespace twbmr {

const char* VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kMet: return "met";
    case Verdict::kNotMet: return "NOT met";
    default: return "undecided: raise --samples";
  }
}

bool MeetsRequirement(const RunMetrics& m, const Requirement& q) {
  return !Failed(m.outcome) && MetricByName(m, q.metric) <= q.max;
}

std::vector<RequirementVerdict> JudgeRequirements(const CostSpec& criteria, const std::vector<ScenarioRobustness>& results) {
  std::vector<RequirementVerdict> out;
  for (const ScenarioRobustness& r : results) {
    const int n = static_cast<int>(r.runs.size());
    for (const Requirement& q : criteria.requirements) {
      RequirementVerdict v{r.scenario, q};
      v.samples = n;
      v.met = static_cast<int>(std::count_if(r.runs.begin(), r.runs.end(), [&](const SampleRun& s) { return MeetsRequirement(s.metrics, q); }));
      std::tie(v.low, v.high) = WilsonInterval(v.met, n);
      if (q.probability >= 1) {
        // Asked of every sample: no interval reaches 1, every sample decides.
        v.verdict = v.met == n ? Verdict::kMet : Verdict::kNotMet;
      } else {
        v.verdict = v.low >= q.probability ? Verdict::kMet : v.high < q.probability ? Verdict::kNotMet : Verdict::kUndecided;
      }
      out.push_back(v);
    }
  }
  return out;
}

int VerdictStatus(const std::vector<RequirementVerdict>& verdicts) {
  bool undecided = false;
  for (const RequirementVerdict& v : verdicts) {
    if (v.verdict == Verdict::kNotMet) return 1;
    undecided = undecided || v.verdict == Verdict::kUndecided;
  }
  return undecided ? 3 : 0;
}

}  // namespace twbmr
