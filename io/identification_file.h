// The file `twbmr identify` writes (docs/model.md §8), read and written here
// only: `parameters: {NAME: {value, std}}` with their correlation, the fit's
// statistics, warnings, the whole identified `plant:`, the robot around it
// (`sensors: {delay, bias}`, `actuator: {time_constant, motor, friction}`) and provenance.
// identify/ fills an IdentificationFile; tune, robustness and simulate read
// the parts they use.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/emitter.h>

#include "core/plant_params.h"
#include "core/robot_parameters.h"
#include "core/uncertainty.h"
#include "io/yaml_reader.h"
#include "job/job.h"

namespace twbmr {

struct IdentificationFile {
  std::string title;  // the first line's comment
  struct Estimate {
    std::string name;  // a robot parameter's name, or sensors.delay
    double value = 0, std_dev = 0;
    std::optional<double> initial;  // none for the latency
    // At a bound of the fit: "lower" or "upper", and the one-sided 95 %
    // limit on the other side, written in place of the std.
    std::string at_bound;
    double limit_95 = 0;
  };
  std::vector<Estimate> estimates;
  Eigen::MatrixXd correlation;  // of the estimates, in their order
  // Parameters held fixed whose uncertainty the stds carry (identify.consider):
  // their names and stds, each estimate's std in its two parts, and the
  // sensitivity d estimate / d considered (estimates by considered).
  struct Consider {
    std::vector<std::string> names;
    std::vector<double> std_dev;
    std::vector<std::string> estimates;
    std::vector<double> std_noise, std_consider;
    Eigen::MatrixXd sensitivity;
  };
  std::optional<Consider> consider;
  struct LatencyRow {
    int delay = 0;
    double cost = 0, time_constant = 0;
  };
  struct Fit {
    std::string method;  // equation_error or multiple_shooting
    int residuals = 0, iterations = 0;
    std::string termination;
    double initial_cost = 0, final_cost = 0, condition = 0;
    std::string covariance;
    double std_scale = 1;
    std::vector<std::pair<std::string, double>> rms;  // by channel
    std::optional<std::vector<LatencyRow>> latency_profile;
  } fit;
  bool interrupted = false;
  std::vector<std::string> warnings;
  PlantParams plant;
  // The robot around the plant.
  std::optional<int> delay;
  std::array<std::optional<double>, kNumBiases> bias{};
  std::optional<double> time_constant;
  std::optional<MotorModel> motor;
  std::optional<FrictionModel> friction;
  // Provenance.
  std::string job, job_hash, log, log_hash, ceres_version;
};

// The file's text (yaml-cpp's emitter).
std::string FormatIdentificationFile(const IdentificationFile& f);

// The robot around the plant, as a result file gives it: what --identified
// applies to every scenario. InputError naming the file, line and key.
IdentifiedRobot ReadIdentifiedRobot(const std::string& path);
// The same from the `sensors:` and `actuator:` keys of a mapping (a gain
// file's tuned_for:), and written back as those keys.
IdentifiedRobot ReadRobotBlocks(MapReader& map);
void EmitIdentifiedRobot(YAML::Emitter& out, const IdentifiedRobot& robot);

// The multivariate normal of a result (docs/model.md §11): its parameters in
// file order (plant parameters, sensor biases, the actuator's lag; the
// latency is applied, not drawn), their stds and the correlation where it
// has one, checked (a correlation matrix, a positive definite covariance).
IdentifiedDistribution ReadIdentifiedDistribution(const std::string& path, double scale);

// The `plant:` mapping of FILE (a result or a job) over base.
PlantParams ReadPlantOf(const std::string& path, const PlantParams& base);

}  // namespace twbmr
