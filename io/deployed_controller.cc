#include "io/deployed_controller.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "io/file_hash.h"
#include "io/job_reader.h"
#include "io/yaml_writer.h"

namespace twbmr {
namespace {

namespace fs = std::filesystem;

// The places a recorded job path may be read from: as written (from where
// tune ran), then from the gain file's folder and each folder above it, so
// that reports/robot/gains.yaml finds configs/robot.yaml from anywhere.
std::vector<std::string> JobCandidates(const std::string& gains, const std::string& job) {
  std::vector<std::string> candidates = {job};
  if (fs::path(job).is_absolute()) return candidates;
  for (fs::path dir = fs::absolute(gains).parent_path();; dir = dir.parent_path()) {
    candidates.push_back((dir / job).lexically_normal().string());
    if (dir == dir.root_path() || dir.empty()) break;
  }
  return candidates;
}

std::string RecordedJob(const std::string& gains, const GainFile& set) {
  if (set.job.empty()) {
    throw InputError(gains + ": job: missing; pass --job JOB for the controller options and the plant");
  }
  std::string changed;
  for (const std::string& candidate : JobCandidates(gains, set.job)) {
    if (!fs::is_regular_file(candidate)) continue;
    const std::string hash = HashFile(candidate);
    // A comparison's set records the hash and its controller (hash:hsmc).
    if (set.job_hash.empty() || set.job_hash == hash || set.job_hash.rfind(hash + ":", 0) == 0) return candidate;
    if (changed.empty()) changed = candidate + " has changed since the set was tuned (" + set.job_hash + ", now " + hash + ")";
  }
  if (!changed.empty()) throw InputError(gains + ": job_hash: " + changed + "; pass --job JOB to export with it anyway");
  throw InputError(gains + ": job: '" + set.job +
                   "' found neither from here nor from the gain file's folder or those above it; pass --job JOB");
}

}  // namespace

std::string ExportProvenance(const DeployedController& c) {
  return fmt::format("gains {} (cost {}); job {} ({}{}); twbmr {}", c.set.path, c.set.cost.empty() ? "not recorded" : c.set.cost,
                     c.job_file, c.job_hash,
                     c.set.job_hash.empty() ? ", no hash recorded in the gain file"
                     : c.set.job_hash == c.job_hash ? ", the job the set was tuned on"
                                                    : ", not the job the set was tuned on (" + c.set.job_hash + ")",
                     TWBMR_VERSION);
}

TunedAgainst TunedAgainstOf(const Job& job) {
  TunedAgainst t;
  std::array<std::vector<double>, kStateSize> biases;
  for (const Scenario& sc : job.scenarios) {
    t.lag = std::max(t.lag, sc.actuator.time_constant);
    if (!sc.sensors.present) continue;
    t.delay = std::max(t.delay, sc.sensors.delay);
    for (int i = 0; i < kStateSize; ++i) biases[i].push_back(sc.sensors.bias[i]);
  }
  if (job.uncertainty) {
    const Drift& d = job.uncertainty->drift;
    for (const ParameterDistribution& b : d.bias) {
      if (b.param != kBiasAlpha) continue;
      t.bias_alpha_drift = b.kind == ParameterDistribution::Kind::kUniform ? std::max(std::abs(b.lower), std::abs(b.upper))
                                                                            : std::abs(b.mean) + 3 * b.std_dev;
    }
    for (const int o : d.delay_offsets) t.delay_drift = std::max(t.delay_drift, std::abs(o));
    t.lag_drift = d.lag_std;
  }
  for (int i = 0; i < kStateSize; ++i) {
    const std::vector<double>& b = biases[i];
    if (b.empty()) continue;
    const bool agree = std::all_of(b.begin(), b.end(), [&](double x) { return x == b.front(); });
    if (agree) {
      t.bias[i] = b.front();
      continue;
    }
    for (const double x : b) t.bias[i] = std::max(t.bias[i], std::abs(x));
    t.differs += std::string(t.differs.empty() ? "" : "; ") + kStateNames[i] + ":";
    for (const Scenario& sc : job.scenarios) {
      if (sc.sensors.present) t.differs += " " + sc.name + " " + YamlFloatText(sc.sensors.bias[i]);
    }
  }
  return t;
}

DeployedController DeployGainFile(const std::string& gain_file, const std::string& job_file,
                                  const std::string& plant_file, Job* job) {
  DeployedController c;
  c.set = ReadGainFile(gain_file);
  c.job_file = job_file.empty() ? RecordedJob(gain_file, c.set) : job_file;
  *job = LoadJob(c.job_file, plant_file);
  ApplyGainFileOptions(c.set, job);
  c.controller = job->controller;
  c.tuned = TunedAgainstOf(*job);
  c.job_hash = HashFile(c.job_file);
  // The model the set was tuned on (an identified plant, say) unless --plant.
  c.plant = plant_file.empty() && c.set.plant ? *c.set.plant : job->plant;
  return c;
}

}  // namespace twbmr
