// The identification report: DIR/report.md with the estimates and the fit
// figure, logged signals against open-loop re-simulations (in short segments
// from the logged state, since the plant is unstable) with the identified and
// the nominal plant.
#pragma once

#include <string>

#include "identify/identifier.h"
#include "objectives/identify_spec.h"
#include "objectives/log_data.h"

namespace twbmr {

// Returns false when gnuplot could not draw the figure (the data is written).
bool WriteIdentifyReport(const std::string& out_dir, const std::string& job_file, const PlantParams& nominal,
                         const IdentifySpec& spec, const LogData& log, const IdentifyResult& result);

}  // namespace twbmr
