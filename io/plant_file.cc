#include "io/plant_file.h"

#include "io/yaml_writer.h"

namespace twbmr {

void EmitPlant(YAML::Emitter& out, const PlantParams& plant) {
  out << YAML::Flow << YAML::BeginMap;
  for (int i = 0; i < kNumPlantParams; ++i) EmitKeyFloat(out, kPlantParamNames[i], PlantParamAt(plant, i));
  out << YAML::EndMap;
}

}  // namespace twbmr
