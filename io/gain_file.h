// A gain set as YAML (docs/model.md §8): the 13 gains as one flow mapping, and the
// controller options the set was tuned with beside them.
#pragma once

#include <optional>
#include <string>

#include <yaml-cpp/emitter.h>

#include "core/gains.h"
#include "core/lowpass.h"
#include "core/plant_params.h"

namespace twbmr {

// What a gain file holds, as read (io/job_reader.h: ReadGainFile).
struct GainFile {
  std::string path;
  Gains gains;
  std::optional<double> boundary_layer;  // controller: options, when the file sets them
  std::optional<double> eps;
  std::optional<LowpassCutoffs> lowpass;  // the measurement filter's cutoffs (Hz), when the file sets them
  std::optional<PlantParams> plant;  // the nominal model it was tuned on (`plant:`)
  // Provenance as written by `twbmr tune` (empty where the file has none).
  std::string job, job_hash, cost;

  bool HasOptions() const { return boundary_layer || eps || lowpass; }
};

// Emits {kx: ..., ..., zeta: ...} as the current value.
void EmitGains(YAML::Emitter& out, const Gains& g);

// Emits the key lowpass: {channel: Hz, ...} of the filtered channels, when any is.
void EmitLowpass(YAML::Emitter& out, const LowpassCutoffs& f);

// The same mapping as one line of text (terminal, CSV cells, reports).
std::string FormatGainsFlow(const Gains& g);

// A gain file of the gains and the options it sets (what Python's
// save_gains writes); comment goes on its first line.
std::string FormatGainFile(const GainFile& file, const std::string& comment);

}  // namespace twbmr
