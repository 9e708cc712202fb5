// An identification's result as its file (io/identification_file.h), and
// as a table.
#pragma once

#include <string>

#include "identify/identifier.h"
#include "io/identification_file.h"

namespace twbmr {

struct IdentifyProvenance {
  std::string job_file, job_hash, log_file, log_hash;
};

IdentificationFile ToIdentificationFile(const IdentifyResult& r, const IdentifyProvenance& p);
std::string FormatIdentifyYaml(const IdentifyResult& r, const IdentifyProvenance& p);

// A table of the estimates for the terminal and the report (Markdown).
std::string FormatEstimatesTable(const IdentifyResult& r);

}  // namespace twbmr
