// The report of a gain set (`twbmr report`, and the end of `twbmr tune`):
// DIR/report.md with figures drawn by gnuplot beside it, reproducing the
// paper's Figs. 3-7, the wheel torques and the tuning convergence, a
// metrics table per scenario and, given a claims file, its verdicts.
#pragma once

#include <optional>
#include <string>

#include "io/claims_file.h"
#include "job/job.h"

namespace twbmr {

struct ReportOptions {
  std::string out_dir;
  std::string gains_file;    // shown in the report
  std::string history_file;  // tuning history (optional): the convergence figure
  std::optional<ClaimsFile> claims;  // a publication's claims to hold the runs against
};

// Returns "" when every figure was drawn, else why they are missing (gnuplot
// not found, or how it failed).
std::string WriteReport(const Job& job, const Gains& gains, const ReportOptions& options);

}  // namespace twbmr
