// Identification from a log (twbmr identify): the log read and its units
// checked, the job's free parameters fitted, the result written (and its
// report), the estimates printed. Exit 1 when the log cannot identify them.
#pragma once

#include <string>

namespace twbmr {

struct IdentifyRunSpec {
  std::string job;
  std::string log;
  std::string out = "identified.yaml";
  std::string report;
  bool quiet = false;
};

int IdentifyFromLog(const IdentifyRunSpec& spec);

}  // namespace twbmr
