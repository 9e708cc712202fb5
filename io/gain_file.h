// A gain set as YAML (docs/model.md §8): the 13 gains as one flow mapping, and the
// controller options the set was tuned with beside them.
#pragma once

#include <optional>
#include <string>

#include <yaml-cpp/emitter.h>

#include "core/gain_set.h"
#include "core/gains.h"
#include "core/lowpass.h"
#include "core/plant_params.h"
#include "job/job.h"

namespace twbmr {

// What a gain file holds, as read.
struct GainFile {
  std::string path;
  Gains gains;
  std::optional<ControllerType> type;    // controller: options, when the file sets them
  std::optional<double> boundary_layer;
  std::optional<double> eps;
  std::optional<LowpassCutoffs> lowpass;  // the measurement filter's cutoffs (Hz), when the file sets them
  std::optional<PlantParams> plant;  // the nominal model it was tuned on (`plant:`)
  // Provenance as written by `twbmr tune` (empty where the file has none).
  std::string job, job_hash, cost;
  // The identification it was tuned against (`tune --identified`): its file
  // and hash, and the robot around the plant it applied (`tuned_for:`).
  std::string identified, identified_hash;
  std::optional<IdentifiedRobot> tuned_for;

  bool HasOptions() const { return type || boundary_layer || eps || lowpass; }
  // The file's boundary layer and eps over the defaults, without its cutoffs,
  // which only a job's Ts can check.
  ControllerOptions Options() const {
    ControllerOptions o;
    if (boundary_layer) o.boundary_layer = *boundary_layer;
    if (eps) o.eps = *eps;
    return o;
  }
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

// A gain set file (docs/model.md §8): a top-level `gains:` mapping of all 13
// names; other top-level keys are allowed beside it, and `controller:` holds
// the options the set was tuned with (boundary_layer, eps, lowpass).
GainFile ReadGainFile(const std::string& path);

// The set's controller options replace the job's and every scenario's; an
// InputError naming `source` when a cutoff is not below a scenario's
// Nyquist rate.
void ApplyControllerOptions(const GainSet& set, Job* job, const std::string& source);

// The file's options, where it sets them, replace the job's and every
// scenario's.
void ApplyGainFileOptions(const GainFile& file, Job* job);

// ReadGainFile, with the options applied to job when given.
Gains LoadGainsFile(const std::string& path, Job* job = nullptr);

}  // namespace twbmr
