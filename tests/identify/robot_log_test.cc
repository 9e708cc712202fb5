// A log as a robot writes it (configs/logs/robot.csv, from the worked
// example configs/identify_robot_log.yaml): its firmware's column names and
// units, a jittering clock, readings 3 samples late with a pitch bias of
// 0.012 rad, torques through a 4 ms lag, made with four RK4 substeps per
// sample where identification takes one, on a plant other than the nominal.
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <algorithm>

#include <gtest/gtest.h>

#include "tests/csv_table.h"

#include "base/input_error.h"
#include "identify/identifier.h"
#include "io/job_reader.h"
#include "io/log_csv.h"
#include "io/log_units.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

struct RobotLog {
  Job job = LoadJob(kSource + "/configs/identify_robot_log.yaml");
  const Scenario& truth() const { return *job.FindScenario("robot_log"); }
  LogData Read() const { return ReadLog(job.identify->log, job.identify->layout); }
};

// The n-th field of the file's line (0-based), as the file writes it.
double Field(const std::string& path, int line, int n) {
  const CsvTable table = ReadCsvTable(path);
  return std::stod(line == 0 ? table.header.at(n) : table.rows.at(line - 1).at(n));
}

TEST(RobotLog, ReadsTheFirmwaresColumnsInSIUnitsOnItsOwnClock) {
  const RobotLog ex;
  const LogData log = ex.Read();
  ASSERT_EQ(log.size(), 12001);
  // pitch_deg is the file's second column: degrees there, radians here.
  EXPECT_NEAR(log.alpha[100], Field(log.file, 101, 1) * M_PI / 180, 1e-15);
  EXPECT_NEAR(log.t[100], Field(log.file, 101, 0), 0);
  // The clock jitters by up to 0.15 ms around 1 ms, and has no gap.
  EXPECT_NEAR(log.Ts, 0.001, 2e-5);
  EXPECT_LT(log.period_min, 0.00095);
  EXPECT_GT(log.period_max, 0.00105);
  EXPECT_LE(log.period_max, 0.0013 + 1e-12);
  ASSERT_EQ(log.segments.size(), 1u);
  const std::string summary = LogSummary(log);
  EXPECT_NE(summary.find("12001 rows"), std::string::npos) << summary;
  EXPECT_NE(summary.find("alpha <- pitch_deg x 0.0174533"), std::string::npos) << summary;
  EXPECT_NE(summary.find("1 segment"), std::string::npos) << summary;
}

TEST(RobotLog, AGapLongerThanTheBoundSplitsTheLogIntoSegments) {
  LogData log;
  for (int k = 0; k < 300; ++k) log.t.push_back(0.001 * k + (k >= 200 ? 0.02 : 0.0) + (k % 2 ? 0.0001 : 0.0));
  FindSegments(&log, 5);
  ASSERT_EQ(log.segments.size(), 2u);
  EXPECT_EQ(log.segments[0], std::make_pair(0, 200));
  EXPECT_EQ(log.segments[1], std::make_pair(200, 300));
  EXPECT_NEAR(log.Ts, 0.001, 2e-4);
  FindSegments(&log, 30);  // 21 ms is jitter to a bound of 30 periods
  EXPECT_EQ(log.segments.size(), 1u);
}

// What a user needs from this log to tune for its robot: the latency
// exactly, the plant within 2 % (m_p) and 5 % (c, J) of the scenario's and
// I_B within 3 of its std, the bias within 0.001 rad and the lag within 30 %.
TEST(RobotLog, IdentifiesTheLatencyTheBiasAndTheLag) {
  const RobotLog ex;
  IdentifySpec spec = *ex.job.identify;
  spec.latency_max = 5;  // the example profiles 0 .. 10; 0 .. 5 holds the answer and halves the time
  const IdentifyResult r = Identify(ex.job.plant, spec, ex.Read());
  EXPECT_TRUE(r.delay_profiled);
  EXPECT_EQ(r.delay, ex.truth().sensors.delay);
  ASSERT_EQ(r.profile.size(), 6u);
  for (const LatencyCandidate& c : r.profile) {
    if (c.delay != r.delay) {
      EXPECT_GT(c.cost, r.profile[r.delay].cost + 2) << "delay " << c.delay;
    }
  }
  const PlantParams& p = ex.truth().plant;
  EXPECT_NEAR(r.plant.m_p, p.m_p, 0.02 * p.m_p);
  EXPECT_NEAR(r.plant.c, p.c, 0.05 * p.c);
  EXPECT_NEAR(r.plant.J, p.J, 0.05 * p.J);
  // Yaw is excited little here: I_B is held to its own std (11 %), within 3 of them.
  const auto ib = std::find_if(r.estimates.begin(), r.estimates.end(),
                               [](const ParameterEstimate& e) { return e.param == PlantParamIndex("I_B"); });
  ASSERT_NE(ib, r.estimates.end());
  EXPECT_LT(ib->std_dev, 0.15 * p.I_B);
  EXPECT_NEAR(r.plant.I_B, p.I_B, 3 * ib->std_dev);
  EXPECT_NEAR(r.bias[0], ex.truth().sensors.bias[kAlpha], 0.001);
  EXPECT_NEAR(r.time_constant, ex.truth().actuator.time_constant, 0.3 * ex.truth().actuator.time_constant);
  // The latency is an estimate with the others: its row is in the correlation.
  ASSERT_EQ(r.estimates.back().param, kDelayParam);
  EXPECT_EQ(r.correlation.rows(), static_cast<int>(r.estimates.size()));
  for (const ParameterEstimate& e : r.estimates) EXPECT_GT(e.std_dev, 0) << EstimateName(e.param);
}

// Degrees read as radians, in any one angle or rate column, stop before the
// fit with the column's name and the scale it needs; the log as the robot
// wrote it, read with its scales, passes.
TEST(RobotLog, AColumnInDegreesWithoutAScaleIsNamedBeforeTheFit) {
  const RobotLog ex;
  EXPECT_NO_THROW(CheckLogUnits(ex.Read(), ex.job.identify->layout));
  const double degree = M_PI / 180;
  for (int signal : {kLogSigAlpha, kLogSigAlphaDot, kLogSigBetaDot}) {
    LogLayout layout = ex.job.identify->layout;
    layout.columns[signal].scale = 1;
    const LogData log = ReadLog(ex.job.identify->log, layout);
    try {
      CheckLogUnits(log, layout);
      ADD_FAILURE() << kLogSignalNames[signal] << " in degrees passed";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("column " + layout.columns[signal].column + " ("), std::string::npos) << what;
      EXPECT_NE(what.find(std::string("identify.columns.") + kLogSignalNames[signal] + ")"), std::string::npos) << what;
      EXPECT_NE(what.find(fmt::format("scale: {:.17g}", degree)), std::string::npos) << what;
    }
  }
  // The pitch's rate against its angle: the slope of consistent units is 1.
  const LogData log = ex.Read();
  EXPECT_NEAR(RateSlope(log, log.alpha, log.alpha_dot, false), 1, 0.05);
}

// A pitch that stays within half a degree, logged in degrees and read as
// radians, stays below 90 "degrees": its rate tells.
TEST(RobotLog, ASmallPitchInDegreesIsToldByItsRate) {
  LogData log;
  log.file = "small.csv";
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.001 * k;
    log.t.push_back(t);
    log.alpha.push_back(0.5 * std::sin(3 * t));                       // degrees
    log.alpha_dot.push_back(0.5 * 3 * std::cos(3 * t) * M_PI / 180);  // rad/s
  }
  FindSegments(&log, 5);
  LogLayout layout = LogLayout::Default();
  EXPECT_NEAR(RateSlope(log, log.alpha, log.alpha_dot, false), 180 / M_PI, 1e-3);
  try {
    CheckLogUnits(log, layout);
    ADD_FAILURE() << "passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("small.csv:1: column alpha: its values are 57.3 times"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace twbmr
