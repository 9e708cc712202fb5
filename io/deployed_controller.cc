#include "io/deployed_controller.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/input_error.h"
#include "io/file_hash.h"
#include "io/identify_reader.h"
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

// The robot a set records, in words.
std::string RobotText(const IdentifiedRobot& r) {
  std::vector<std::string> parts;
  if (r.delay) parts.push_back(fmt::format("latency {} samples", *r.delay));
  for (int b = 0; b < kNumBiases; ++b) {
    if (r.bias[b]) parts.push_back(fmt::format("{} bias {}", kBiasChannelNames[b], YamlFloatText(*r.bias[b])));
  }
  if (r.time_constant) parts.push_back(fmt::format("lag {} s", YamlFloatText(*r.time_constant)));
  if (r.torque_limit) parts.push_back(fmt::format("torque limit {} N m", YamlFloatText(*r.torque_limit)));
  if (r.motor) {
    parts.push_back(fmt::format("motor {} N m, {} rad/s", YamlFloatText(r.motor->stall_torque), YamlFloatText(r.motor->no_load_speed)));
  }
  if (r.friction) parts.push_back(fmt::format("friction {} N m", YamlFloatText(r.friction->coulomb)));
  return parts.empty() ? "nothing" : fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace

std::string IdentifiedFor(const std::string& gain_file, const GainFile& set, const std::string& given,
                          std::vector<std::string>* notes) {
  if (set.identified.empty()) return given;
  const std::string tuned = fmt::format("{} was tuned for the robot of {} ({})", gain_file, set.identified,
                                        set.tuned_for ? RobotText(*set.tuned_for) : "no robot recorded");
  if (!given.empty()) {
    if (HashFile(given) != set.identified_hash) {
      notes->push_back(tuned + "; this run uses " + given + " instead, and so does anything exported from it");
    }
    return given;
  }
  for (const std::string& candidate : JobCandidates(gain_file, set.identified)) {
    if (fs::is_regular_file(candidate) && HashFile(candidate) == set.identified_hash) return candidate;
  }
  notes->push_back(tuned + ", which is not found unchanged from here or the gain file's folders: its recorded robot is "
                   "applied to the job's plant; pass --identified FILE for the plant too");
  return "";
}

Job LoadJobForGainFile(const std::string& job_file, const std::string& plant_file, const std::string& identified,
                       const std::string& gain_file) {
  if (gain_file.empty()) return LoadJob(job_file, plant_file, identified);
  const GainFile set = ReadGainFile(gain_file);
  std::vector<std::string> notes;
  const std::string file = IdentifiedFor(gain_file, set, identified, &notes);
  Job job = LoadJob(job_file, plant_file, file);
  if (file.empty() && set.tuned_for) ApplyRobot(*set.tuned_for, gain_file + " tuned_for", &job);
  job.warnings.insert(job.warnings.end(), notes.begin(), notes.end());
  return job;
}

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
    if (!t.motor.present && sc.actuator.motor.present) t.motor = sc.actuator.motor;
    if (t.coulomb == 0) t.coulomb = sc.actuator.friction.coulomb;
    if (t.encoder_counts == 0 && sc.sensors.present) t.encoder_counts = sc.sensors.encoder_counts;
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
                                  const std::string& plant_file, const std::string& identified, Job* job) {
  DeployedController c;
  c.set = ReadGainFile(gain_file);
  c.job_file = job_file.empty() ? RecordedJob(gain_file, c.set) : job_file;
  *job = LoadJobForGainFile(c.job_file, plant_file, identified, gain_file);
  ApplyGainFileOptions(c.set, job);
  c.controller = job->controller;
  c.tuned = TunedAgainstOf(*job);
  c.job_hash = HashFile(c.job_file);
  // The model the set was tuned on (an identified plant, say) unless --plant.
  c.plant = plant_file.empty() && c.set.plant ? *c.set.plant : job->plant;
  return c;
}

}  // namespace twbmr
