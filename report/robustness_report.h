// The summary of a Monte-Carlo verification (verify/robustness.h): fall
// rates, requirement fractions with Wilson intervals, metric quantiles, and
// DIR/samples.csv, DIR/summary.csv and DIR/report.md with its figures.
#pragma once

#include <string>
#include <vector>

#include "verify/nominal_runs.h"
#include "verify/robustness.h"

namespace twbmr {

// The printed summary; writes samples.csv and report.md (with figures) into
// options.out_dir when it is not empty.
// nominal: the set's nominal run of each scenario of results, in that order
// (RecordNominalRuns): the steady torques the report draws.
std::string SummariseRobustness(const Job& job, const Uncertainty& u, const CostSpec& criteria,
                                const std::vector<ScenarioRobustness>& results, const std::vector<RecordedRun>& nominal,
                                const RobustnessOptions& options);

}  // namespace twbmr
