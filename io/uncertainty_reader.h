// The job's `uncertainty:` section (docs/model.md §11) and the identification result
// it may draw from.
#pragma once

#include <string>
#include <vector>

#include "core/uncertainty.h"
#include "io/yaml_reader.h"

namespace twbmr {

// identified_override: a result file given on the command line
// (tune --identified) in place of `identified.file`. Every sample up to
// `samples` is drawn once here, so that an impossible distribution is an
// InputError naming the key before anything runs. A `parameters` entry
// that overrides an identified parameter adds a warning.
Uncertainty ReadUncertainty(MapReader r, const PlantParams& nominal, const std::string& job_file,
                            const std::string& identified_override, std::vector<std::string>* warnings);

// Draws samples 0 .. n-1 of u's stream; an InputError naming `where` when one cannot be drawn.
void CheckDraws(const Uncertainty& u, const PlantParams& nominal, int n, Stream stream, const std::string& where);

}  // namespace twbmr
