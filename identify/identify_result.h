// The identification result file (docs/model.md §8): `parameters: {NAME: {value, std}}`
// plus the correlation, fit statistics, warnings, provenance and the whole
// identified `plant:` (which `--plant FILE` of simulate and tune reads).
#pragma once

#include <string>

#include "identify/identifier.h"

namespace twbmr {

struct IdentifyProvenance {
  std::string job_file, job_hash, log_file, log_hash;
};

std::string FormatIdentifyYaml(const IdentifyResult& r, const IdentifyProvenance& p);

// A table of the estimates for the terminal and the report (Markdown).
std::string FormatEstimatesTable(const IdentifyResult& r);

}  // namespace twbmr
