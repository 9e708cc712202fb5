// The motor and the gearbox identified from a log (configs/identify_motor.yaml
// and configs/logs/motor.csv, which `twbmr log` wrote from its `excited`
// scenario): the scenario's actuator is the truth the fit does not see.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "identify/identifier.h"
#include "identify/synthetic_log.h"
#include "io/job_reader.h"
#include "io/log_csv.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

const ParameterEstimate& EstimateOf(const IdentifyResult& r, int param) {
  for (const ParameterEstimate& e : r.estimates) {
    if (e.param == param) return e;
  }
  ADD_FAILURE() << "no estimate of " << RobotParamName(param);
  return r.estimates.front();
}

// Within `relative` of the truth, and the truth within 3 of the estimate's std.
void ExpectRecovered(const IdentifyResult& r, int param, double truth, double relative) {
  const ParameterEstimate& e = EstimateOf(r, param);
  EXPECT_NEAR(e.value, truth, relative * truth) << RobotParamName(param);
  EXPECT_NEAR(e.value, truth, 3 * e.std_dev) << RobotParamName(param) << " std " << e.std_dev;
  EXPECT_FALSE(e.at_bound) << RobotParamName(param);
}

TEST(MotorLog, RecoversTheMotorAndTheFrictionOfARobotWhoseMotorsSaturate) {
  const Job job = LoadJob(kSource + "/configs/identify_motor.yaml");
  const Scenario& truth = *job.FindScenario("excited");
  ASSERT_NE(truth.actuator.motor.stall_torque, job.actuator.motor.stall_torque) << "the fit starts elsewhere";
  const IdentifyResult r = Identify(job.plant, *job.identify, ReadLog(job.identify->log, job.identify->layout));
  ExpectRecovered(r, kMotorStall, truth.actuator.motor.stall_torque, 0.05);
  ExpectRecovered(r, kMotorNoLoad, truth.actuator.motor.no_load_speed, 0.05);
  ExpectRecovered(r, kFrictionCoulomb, truth.actuator.friction.coulomb, 0.10);
  ExpectRecovered(r, PlantParamIndex("m_p"), truth.plant.m_p, 0.02);
  EXPECT_EQ(r.motor.drive, MotorDrive::kCurrent);
}

// A log in which the motors never reach their voltage limit cannot tell a
// motor from a torque source: the fit says so rather than report a limit
// it pushed up to the largest torque asked.
TEST(MotorLog, SaysTheMotorIsNotIdentifiableFromALogThatNeverSaturates) {
  const Job job = LoadJob(kSource + "/configs/identify_motor.yaml");
  Scenario quiet = *job.FindScenario("excited");
  quiet.excitation.u1.amplitude = 10;
  quiet.excitation.u2.amplitude = 2;
  const LogData log = MakeSyntheticLog(job.plant, *job.gains, quiet, *job.log);
  try {
    Identify(job.plant, *job.identify, log);
    FAIL() << "a log without saturation identified the motor";
  } catch (const NotIdentifiable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("actuator.motor.stall_torque and no_load_speed are not identifiable"), std::string::npos) << what;
    EXPECT_NE(what.find("voltage limit"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace twbmr
