// A gain set as YAML (SPEC §8): the 13 gains as one flow mapping.
#pragma once

#include <string>

#include <yaml-cpp/emitter.h>

#include "core/gains.h"

namespace twbmr {

// Emits {kx: ..., ..., zeta: ...} as the current value.
void EmitGains(YAML::Emitter& out, const Gains& g);

// The same mapping as one line of text (terminal, CSV cells, reports).
std::string FormatGainsFlow(const Gains& g);

}  // namespace twbmr
