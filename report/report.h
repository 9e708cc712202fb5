// The report of a gain set (`twbmr report`, and the end of `twbmr tune`):
// DIR/report.md with figures drawn by gnuplot beside it, reproducing the
// paper's Figs. 3-7, the wheel torques and the tuning convergence, plus a
// metrics table per scenario against the paper's reported values.
#pragma once

#include <string>

#include "io/job.h"

namespace twbmr {

struct ReportOptions {
  std::string out_dir;
  std::string gains_file;    // shown in the report
  std::string history_file;  // tuning history (optional): the convergence figure
};

// Returns "" when every figure was drawn, else why they are missing (gnuplot
// not found, or how it failed).
std::string WriteReport(const Job& job, const Gains& gains, const ReportOptions& options);

}  // namespace twbmr
