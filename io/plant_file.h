// A plant as the YAML mapping docs/model.md §1 names (`plant: {D: ..., c: ...}`): in
// identification results and gain files, the nominal model of the run.
#pragma once

#include <yaml-cpp/emitter.h>

#include "core/plant_params.h"

namespace twbmr {

// Emits {D: ..., ..., c: ...} (every parameter, in kPlantParamNames order).
void EmitPlant(YAML::Emitter& out, const PlantParams& plant);

}  // namespace twbmr
