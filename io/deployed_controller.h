// A gain set made ready to deploy (`twbmr export`): its gains, the options
// and nominal model of its job, and the loop it was tuned against.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/plant_params.h"
#include "io/gain_file.h"
#include "job/job.h"

namespace twbmr {

// The loop a set was tuned against, for the firmware side to compare with
// its robot: over the job's scenarios, the longest sensor delay and motor
// lag, and per channel the sensors' bias where every scenario agrees, else
// the largest magnitude (differs names the channels that differ).
struct TunedAgainst {
  int delay = 0;                          // samples
  double lag = 0;                         // s, the motor's time constant
  std::array<double, kStateSize> bias{};  // in the state's order and units
  std::string differs;                    // "alpha: balance 0.005, track -0.005", or ""
  // The job's drift around them (uncertainty.drift), 0 where it has none:
  double bias_alpha_drift = 0;  // rad, the largest offset drawn (uniform), or |mean| + 3 std (normal)
  int delay_drift = 0;          // samples, the largest offset either way
  double lag_drift = 0;         // the relative std of the lag
  // The motor and the gearbox of the job's first scenario that has them
  // (docs/model.md §13); absent: an ideal torque source.
  MotorModel motor;
  double coulomb = 0;    // N m per wheel
  // Motors on a plain duty: the exported controller gives their duty (NAME_duty).
  bool VoltageDrive() const { return motor.present && motor.drive == MotorDrive::kVoltage; }
  int encoder_counts = 0;  // counts per revolution; 0: v and beta_dot measured directly
};
TunedAgainst TunedAgainstOf(const Job& job);

// What a deployed controller needs: the gains, its options, its model.
struct DeployedController {
  GainFile set;                   // the gains and where they came from
  ControllerOptions controller;   // the job's, with the set's options applied
  PlantParams plant;              // the controller's nominal model
  std::string job_file, job_hash; // the job the options came from, hashed now
  TunedAgainst tuned;             // the loop the job tuned the set against
};

// Where the gain file and the job came from, in one line (a comment of every export).
std::string ExportProvenance(const DeployedController& c);

// The identification a command runs a gain set against: `given`
// (--identified) when given, else the one the set was tuned against
// (`tuned_for:`), looked for as the job is and accepted where it still
// hashes as recorded; "" where the set records none. What the set was tuned
// for and what the command runs differ aloud: each difference is a line of
// `notes` (a given file that is not the recorded one, a recorded one that
// cannot be found or has changed).
std::string IdentifiedFor(const std::string& gain_file, const GainFile& set, const std::string& given,
                          std::vector<std::string>* notes);

// The job of a command that runs a gain set: LoadJob with the
// identification IdentifiedFor gives; where the set's recorded one cannot
// be read, the robot it recorded (its latency, biases and lag) is applied
// to every scenario instead. Notes go to the job's warnings.
Job LoadJobForGainFile(const std::string& job_file, const std::string& plant_file, const std::string& identified,
                       const std::string& gain_file);

// The set of the gain file with its job: job_file when given, else the one
// the gain file names, looked for as written, then from the gain file's
// folder and each folder above it, and accepted only where it still hashes
// to the recorded job_hash. plant_file, when given, replaces the nominal
// model; the identification is IdentifiedFor's. The job read, with the set's
// options applied, goes to job.
DeployedController DeployGainFile(const std::string& gain_file, const std::string& job_file,
                                  const std::string& plant_file, const std::string& identified, Job* job);

}  // namespace twbmr
