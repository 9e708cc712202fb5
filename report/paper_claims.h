// What the report says of a publication's claims (a claims file,
// io/claims_file.h): the verdicts of a set's runs against the figures it
// claims, and, where the limit's claims are missed, why (the linearised
// loop, the pole designs and the overshoot sweep beside the report).
#pragma once

#include <string>
#include <vector>

#include "core/gains.h"
#include "io/claims_file.h"
#include "job/job.h"
#include "objectives/metrics.h"

namespace twbmr {

// The claims table; m holds the metrics of the job's scenarios in order. A
// claim about a scenario the job does not have is left out.
std::string Verdicts(const ClaimsFile& claims, const Job& job, const Gains& g, const std::vector<RunMetrics>& m);

// Why the set misses the limit's claims, or empty when it meets them.
std::string LimitAnalysis(const ClaimsFile& claims, const Job& job, const std::vector<RunMetrics>& m,
                          const std::string& dir);

}  // namespace twbmr
