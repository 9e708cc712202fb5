// The twbmr executable as a user runs it: simulate, its metrics and the command line's errors.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/apps/run_twbmr.h"
#include "tests/csv_table.h"

namespace {

using namespace twbmr_test;
using twbmr::CsvTable;
using twbmr::ParseCsvTable;
using twbmr::ReadCsvTable;

TEST(Cli, SimulateWritesTheCsvAndPrintsMetrics) {
  const std::string out = testing::TempDir() + "cli_balance.csv";
  const Result r = RunTwbmr("simulate " + kSource + "/configs/paper.yaml --scenario balance --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("settle_alpha"), std::string::npos);
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,beta,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R,e_x,e_y,e_beta,x_d,y_d,beta_d,wheel_L,wheel_R");
  int lines = 1;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 10002);
}

// The torque-rate and saturation metrics of the robot set with its motor,
// recomputed from the run's CSV by their definitions: the steady rate is
// sum |u1[k] - u1[k-1]| over the pairs from t_{k-1} >= T/2 on, over T/2; the
// saturation the fraction of rows at which a wheel's torque is at the limit.
TEST(Cli, TorqueRateAndSaturationAreTheirDefinitionsOverTheRunsCsv) {
  const std::string out = testing::TempDir() + "cli_robot_track.csv";
  const Result r = RunTwbmr("simulate " + kSource + "/configs/robot.yaml --gains " + kSource +
                            "/reports/robot/gains.yaml --scenario track --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const CsvTable run = ReadCsvTable(out);
  std::vector<std::array<double, 5>> rows;  // t, u1, T_L, T_R, u2
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    rows.push_back({run.Number(k, "t"), run.Number(k, "u1"), run.Number(k, "T_L"), run.Number(k, "T_R"), run.Number(k, "u2")});
  }
  const double T = rows.back()[0];
  double late = 0, late_TL = 0, late_TR = 0, late_u2 = 0;
  int at_limit = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0 && rows[k - 1][0] >= T / 2) {
      late += std::abs(rows[k][1] - rows[k - 1][1]);
      late_TL += std::abs(rows[k][2] - rows[k - 1][2]);
      late_TR += std::abs(rows[k][3] - rows[k - 1][3]);
      late_u2 += std::abs(rows[k][4] - rows[k - 1][4]);
    }
    if (std::abs(rows[k][2]) >= 50 || std::abs(rows[k][3]) >= 50) ++at_limit;
  }
  // The table's row of that metric: its name, its unit, then the run's value.
  const auto printed = [&](const std::string& name) {
    const auto at = r.output.find("\n" + name + " ");
    if (at == std::string::npos) return -1.0;
    std::istringstream row(r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1));
    std::string last;
    for (std::string cell; row >> cell;) last = cell;
    return std::stod(last);
  };
  EXPECT_NEAR(printed("chatter_u1_late"), late / (T / 2), 1e-5 * late / (T / 2));
  EXPECT_NEAR(printed("chatter_u2_late"), late_u2 / (T / 2), 1e-5 * late_u2 / (T / 2));
  EXPECT_NEAR(printed("chatter_TL_late"), late_TL / (T / 2), 1e-5 * late_TL / (T / 2));
  EXPECT_NEAR(printed("chatter_TR_late"), late_TR / (T / 2), 1e-5 * late_TR / (T / 2));
  // Each wheel's rate is at most half the sum of u1's and u2's (T = (u1 -+ u2) / 2).
  EXPECT_LE(late_TL, 0.5 * (late + late_u2) * (1 + 1e-9));
  EXPECT_NEAR(printed("saturation"), static_cast<double>(at_limit) / rows.size(), 1e-6);
  EXPECT_GT(at_limit, 0);  // the line's start rides the limit
}

// Half a second from 1 rad is too short to settle: every settling time of
// such a run is "never", in tables, in sweep's lines and as inf in its CSV.
TEST(Cli, ASettlingTimeThatNeverCameIsNever) {
  const std::string dir = FreshDir("never_settles");
  std::filesystem::create_directories(dir);
  std::string job = ReadAll(kSource + "/tests/data/tune_small.yaml");
  job.replace(job.find("duration: 4"), 11, "duration: 0.5");
  std::ofstream(dir + "/job.yaml") << job;
  const Result sim = RunTwbmr("simulate " + dir + "/job.yaml");
  ASSERT_EQ(sim.status, 0) << sim.output;
  EXPECT_NE(sim.output.find("scenario balance: completed"), std::string::npos) << sim.output;
  for (const char* metric : {"settle_alpha", "settle_all"}) {
    const auto at = sim.output.find(std::string(metric) + " ");
    ASSERT_NE(at, std::string::npos) << sim.output;
    EXPECT_EQ(sim.output.substr(at, sim.output.find('\n', at) - at).find("never") != std::string::npos, true) << sim.output;
  }
  const Result sweep = RunTwbmr("sweep " + dir + "/job.yaml --stage balancing --requirement overshoot_alpha --values 0.3 --quiet --out " + dir + "/sweep");
  ASSERT_EQ(sweep.status, 0) << sweep.output;
  EXPECT_NE(sweep.output.find("0.3: never settles"), std::string::npos) << sweep.output;
  EXPECT_NE(ReadAll(dir + "/sweep/sweep.csv").find(",1,inf,"), std::string::npos);
  // A tuned set that never settles in a scenario of its cost says so.
  const Result tune = RunTwbmr("tune " + dir + "/job.yaml --quiet --no-report --out " + dir + "/tuned");
  ASSERT_EQ(tune.status, 0) << tune.output;
  EXPECT_NE(tune.output.find("warning: the tuned set never settles in scenario 'balance'"), std::string::npos) << tune.output;
}

TEST(Cli, BadJobExitsTwoNamesTheLineAndWritesNothing) {
  const std::string job = testing::TempDir() + "cli_bad.yaml";
  std::ofstream(job) << "plant: {m_p: -1}\nscenarios:\n  - {name: a}\n";
  const std::string out = testing::TempDir() + "cli_bad_out.csv";
  std::filesystem::remove(out);
  const Result r = RunTwbmr("simulate " + job + " --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(job + ":1:14: plant.m_p: must be > 0, got -1"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, UnknownScenarioAndMissingGainsExitTwo) {
  Result r = RunTwbmr("simulate " + kSource + "/configs/paper.yaml --scenario nowhere");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no scenario named 'nowhere'"), std::string::npos) << r.output;
  const std::string job = testing::TempDir() + "cli_nogains.yaml";
  std::ofstream(job) << "scenarios:\n  - {name: a, duration: 1}\n";
  r = RunTwbmr("simulate " + job);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("gains: missing"), std::string::npos) << r.output;
}

TEST(Cli, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(RunTwbmr("simulate").status, 2);
  EXPECT_EQ(RunTwbmr("frobnicate").status, 2);
  EXPECT_EQ(RunTwbmr("simulate --help").status, 0);
}

}  // namespace
