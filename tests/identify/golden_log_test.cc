// The public golden logs (tests/data/golden/robot_log_golden*): a robot's
// log written by an independent implementation of the model, with its
// truth. The robot started logging with its motor at rest, so the wheels'
// torque rose through the lag from 0 while the first command was already
// tens of N m: the fit must not depend on the motor's state at the log's
// first row.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "identify/fit.h"
#include "identify/identifier.h"
#include "identify/identify_result.h"
#include "identify/misfit.h"
#include "identify/synthetic_log.h"
#include "io/identification_file.h"
#include "io/job_reader.h"
#include "io/log_csv.h"
#include "tests/temp_file.h"

namespace twbmr {
namespace {

const std::string kGolden = std::string(TWBMR_SOURCE_DIR) + "/tests/data/golden/";

// The truth file's values, read with yaml-cpp alone (not twbmr's readers).
struct Truth {
  YAML::Node file = YAML::LoadFile(kGolden + "robot_log_golden_truth.yaml");
  double Plant(const std::string& name) const { return file["plant"][name].as<double>(); }
  int delay() const { return file["sensors"]["delay"].as<int>(); }
  double bias_alpha() const { return file["sensors"]["bias"]["alpha"].as<double>(); }
  double lag() const { return file["actuator"]["time_constant"].as<double>(); }
  // The truth of a free parameter of the golden job.
  double Of(int param) const {
    if (param == kBiasAlpha) return bias_alpha();
    if (param == kActuatorTau) return lag();
    if (param == kDelayParam) return delay();
    return Plant(RobotParamName(param));
  }
};

struct GoldenJob {
  Job job = LoadJob(kGolden + "robot_log_golden.yaml");
  LogData Read(const std::string& csv) const { return ReadLog(kGolden + csv, job.identify->layout); }
  IdentifyResult Fit(const LogData& log) const { return Identify(job.plant, *job.identify, log); }
};

// The log from row `first` on: a log that starts mid-run, the motor's
// torque there neither 0 nor the first command.
LogData FromRow(LogData log, int first) {
  for (std::vector<double>* v : {&log.t, &log.alpha, &log.v, &log.alpha_dot, &log.beta_dot, &log.T_L, &log.T_R}) {
    v->erase(v->begin(), v->begin() + first);
  }
  FindSegments(&log, 5);
  return log;
}

void ExpectTruthWithin(const IdentifyResult& r, double relative) {
  const Truth truth;
  EXPECT_EQ(r.delay, truth.delay());
  for (const ParameterEstimate& e : r.estimates) {
    const double t = truth.Of(e.param);
    EXPECT_NEAR(e.value, t, relative * std::abs(t)) << EstimateName(e.param);
  }
}

TEST(GoldenLog, TheNoiselessLogGivesTheExactLatencyAndEveryParameter) {
  const GoldenJob g;
  const IdentifyResult r = g.Fit(g.Read("robot_log_golden_noiseless.csv"));
  ExpectTruthWithin(r, 1e-6);
  // At the truth the fit leaves nothing: the noise is below 1e-8.
  EXPECT_LT(r.final_cost, 1e-3);
}

TEST(GoldenLog, TheNoisyLogGivesTheExactLatencyAndEveryTruthWithinThreeSigma) {
  const GoldenJob g;
  const IdentifyResult r = g.Fit(g.Read("robot_log_golden.csv"));
  const Truth truth;
  EXPECT_EQ(r.delay, truth.delay());
  for (const ParameterEstimate& e : r.estimates) {
    if (e.param == kDelayParam) continue;
    ASSERT_GT(e.std_dev, 0) << EstimateName(e.param);
    EXPECT_LT(std::abs(e.value - truth.Of(e.param)), 3 * e.std_dev) << EstimateName(e.param) << " = " << e.value;
  }
}

TEST(GoldenLog, ALogThatStartsMidRunGivesTheSameTruth) {
  const GoldenJob g;
  // 2.5 s in, the robot is moving and its motor's torque is its own.
  ExpectTruthWithin(g.Fit(FromRow(g.Read("robot_log_golden_noiseless.csv"), 2500)), 1e-6);
}

// The job guessed I_C at 0.002 where the robot's is 0.4: the residuals stay
// above the noise, and of the parameters the job holds fixed, freeing I_C
// explains the most (freeing K explains the yaw's part: I_C + 2 K enters it).
TEST(GoldenLog, AMisfitNamesTheParameterTheJobGuessedWrong) {
  GoldenJob g;
  g.job.plant.I_C = 0.002;
  IdentifySpec spec = *g.job.identify;
  spec.max_iterations = 25;
  const LogData aligned = AlignReadings(g.Read("robot_log_golden_noiseless.csv"), Truth().delay(), spec.latency_max);
  IdentifyResult fit = FitAtDelay(g.job.plant, spec, aligned, false);
  ASSERT_GT(*std::max_element(fit.rms_whitened.begin(), fit.rms_whitened.end()), kMisfitRatio);
  const std::vector<FreeingGain> gains = GainsOfFreeing(g.job.plant, spec, aligned, fit);
  ASSERT_FALSE(gains.empty());
  EXPECT_EQ(RobotParamName(gains.front().param), "I_C");
  EXPECT_GT(gains.front().reduction, 0.5);
  WarnAboutMisfit(g.job.plant, spec, aligned, &fit);
  ASSERT_FALSE(fit.warnings.empty());
  EXPECT_NE(fit.warnings.back().find("freeing I_C would lower the cost by"), std::string::npos) << fit.warnings.back();
}

// A motor that does not lag: the lag ends at its lower bound 0, which is a
// result with a one-sided limit, and the file it writes is one tune reads.
TEST(GoldenLog, AMotorWithoutLagIsAResultAtItsBound) {
  Job job = LoadJob(std::string(TWBMR_SOURCE_DIR) + "/configs/identify_robot_log.yaml");
  Scenario sc = *job.FindScenario("robot_log");
  sc.actuator.time_constant = 0;
  const LogData log = MakeSyntheticLog(job.plant, *job.gains, sc, *job.log);
  IdentifySpec spec = *job.identify;
  spec.latency_max = 0;
  const IdentifyResult r = Identify(job.plant, spec, AlignReadings(log, sc.sensors.delay, 0));
  const auto lag = std::find_if(r.estimates.begin(), r.estimates.end(), [](const ParameterEstimate& e) { return e.param == kActuatorTau; });
  ASSERT_NE(lag, r.estimates.end());
  EXPECT_EQ(lag->value, 0);
  EXPECT_TRUE(lag->at_bound && lag->at_lower);
  EXPECT_GT(lag->limit_95, 0);
  EXPECT_LT(lag->limit_95, 3e-4);  // within 0.3 ms of a lag of 0
  const std::string file = WriteTemp(FormatIdentifyYaml(r, {}));
  const YAML::Node written = YAML::LoadFile(file);
  EXPECT_EQ(written["parameters"]["actuator.time_constant"]["at_bound"].as<std::string>(), "lower");
  // The format's std beside it: the half-normal's whose 95 % point is the limit.
  EXPECT_NEAR(written["parameters"]["actuator.time_constant"]["std"].as<double>(), lag->limit_95 / 1.6448536269514722, 1e-18);
  EXPECT_EQ(ReadIdentifiedRobot(file).time_constant.value(), 0);
  const IdentifiedDistribution drawn = ReadIdentifiedDistribution(file, 1);
  for (int p : drawn.params) EXPECT_NE(p, kActuatorTau);  // applied as it is, not drawn
}

}  // namespace
}  // namespace twbmr
