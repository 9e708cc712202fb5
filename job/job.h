// A job file (docs/model.md §9): plant, controller, gains, scenarios and, for the tuner
// and the identifier, what to search. Plain aggregates with defaults.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/gains.h"
#include "core/plant_params.h"
#include "core/robot_parameters.h"
#include "core/scenario.h"
#include "core/uncertainty.h"
#include "objectives/identify_spec.h"
#include "job/tuning_spec.h"

namespace twbmr {

// The robot around an identified plant (its latency, sensor biases and
// motor lag), as an identification result gives it and --identified applies
// to every scenario; absent entries were not identified. The torque limit
// per wheel is its motors' datasheet value, which a log cannot tell: a
// result file carries it when its user writes it there.
struct IdentifiedRobot {
  std::optional<int> delay;
  std::array<std::optional<double>, kNumBiases> bias{};
  std::optional<double> time_constant;
  std::optional<double> torque_limit;  // N m per wheel
  std::optional<MotorModel> motor;     // an identified motor (docs/model.md §13)
  std::optional<FrictionModel> friction;
};

struct Job {
  std::string file;                 // where it was read from (messages, relative paths)
  PlantParams plant;                // the controller's nominal model
  ControllerOptions controller;     // job-level controller options
  std::optional<Gains> gains;       // absent when the job leaves them to --gains
  SensorModel sensors;              // the job-level `sensors:`, every scenario's default
  ActuatorModel actuator;           // the job-level `actuator:`, every scenario's default
  std::vector<Scenario> scenarios;  // resolved: overrides applied
  std::optional<TuningSpec> tuning; // the `tuning:` section, when present
  std::optional<IdentifySpec> identify;  // the `identify:` section
  std::optional<LogSpec> log;            // the `log:` section (synthetic logs)
  std::optional<Uncertainty> uncertainty;  // the `uncertainty:` section (docs/model.md §11)
  std::optional<CostSpec> robustness;      // what `twbmr robustness` checks (scenarios, requirements)
  // The identification read with --identified: its file, hashed when read,
  // and the robot around its plant that every scenario now has.
  std::string identified_file, identified_hash;
  std::optional<IdentifiedRobot> identified_robot;
  // What reading it found doubtful but not wrong: an identification result
  // overriding the job's values, say. The commands print them.
  std::vector<std::string> warnings;

  // The scenario of that name, or nullptr.
  const Scenario* FindScenario(const std::string& name) const {
    for (const Scenario& s : scenarios) {
      if (s.name == name) return &s;
    }
    return nullptr;
  }
};

}  // namespace twbmr
