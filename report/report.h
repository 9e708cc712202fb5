// The report of a gain set (`twbmr report`, and the end of `twbmr tune`):
// DIR/report.md with figures drawn by gnuplot beside it (those of a figures
// file, the tuning convergence, and each scenario no other figure draws), a
// metrics table per scenario and, given a claims file, its verdicts.
#pragma once

#include <optional>
#include <string>

#include "io/claims_file.h"
#include "io/figures_file.h"
#include "job/job.h"
#include "verify/nominal_runs.h"

namespace twbmr {

struct ReportOptions {
  std::string out_dir;
  std::string gains_file;    // shown in the report
  std::string history_file;  // tuning history (optional): the convergence figure
  std::optional<ClaimsFile> claims;    // a publication's claims to hold the runs against
  std::optional<FiguresFile> figures;  // the figures to draw, and pictures to show
  int processes = 1;                   // gnuplot processes drawing the figures at once
};

// Returns "" when every figure was drawn, else why they are missing (gnuplot
// not found, or how it failed).
// runs: the set's nominal run of every scenario of the job, in job order
// (RecordNominalRuns).
std::string WriteReport(const Job& job, const Gains& gains, const std::vector<RecordedRun>& runs,
                        const ReportOptions& options);

}  // namespace twbmr
