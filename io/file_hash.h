// Provenance of result files: which job (and which log) produced them.
#pragma once

#include <string>

namespace twbmr {

// FNV-1a 64 of a file's bytes, as "fnv1a64:<hex>".
std::string HashFile(const std::string& path);

}  // namespace twbmr
