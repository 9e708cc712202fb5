// The CSV of a run (SPEC §8).
#pragma once

#include <string>
#include <vector>

#include "core/simulator.h"
#include "objectives/metrics.h"

namespace twbmr {

inline constexpr const char* kRunCsvHeader = "t,x,y,beta,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R,e_x,e_y,e_beta,x_d,y_d,beta_d";

// The rows as CSV text, numbers printed shortest-round-trip (exact).
std::string FormatRunCsv(const std::vector<Sample>& rows);

// All rows of a run, kept (for files and figures; the tuner keeps none).
std::vector<Sample> RecordRun(const PlantParams& nominal, const Gains& gains, const Scenario& sc,
                              RunSummary* summary = nullptr);

// The metrics of recorded rows (the same as EvaluateScenario's).
RunMetrics MetricsOfRows(const std::vector<Sample>& rows, const Scenario& sc, const RunSummary& summary);

}  // namespace twbmr
