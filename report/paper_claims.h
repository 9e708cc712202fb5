// What the report says of the paper's claims (its Section 4): the verdicts
// of a set's runs against the paper's figures, and, where the balance claim
// is missed, why (the linearised loop, the pole designs and the overshoot
// sweep beside the report). Only a job with the paper's cases gets them.
#pragma once

#include <string>
#include <vector>

#include "core/gains.h"
#include "io/job.h"
#include "objectives/metrics.h"

namespace twbmr {

// A job whose `balance` starts from rest at alpha(0) = 1 rad (docs/model.md §6).
bool HasThePapersCases(const Job& job);

// The claims table; m holds the metrics of the job's scenarios in order.
std::string Verdicts(const Job& job, const Gains& g, const std::vector<RunMetrics>& m);

// Why the set misses the balance claim, or empty when it meets it.
std::string BalanceLimit(const Job& job, const std::vector<RunMetrics>& m, const std::string& dir);

}  // namespace twbmr
