// twbmr log and twbmr identify as a user runs them, end to end.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/apps/run_twbmr.h"
#include "tests/same_text.h"
#include <yaml-cpp/yaml.h>

namespace {

using namespace twbmr_test;

namespace fs = std::filesystem;

TEST(IdentifyCli, TheShippedLogIsReproducedByTwbmrLog) {
  // configs/logs/excited.csv is what `twbmr log configs/identify.yaml` writes.
  const std::string out = testing::TempDir() + "excited.csv";
  const Result r = RunTwbmr("log configs/identify.yaml --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream a(out), b(kSource + "/configs/logs/excited.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_TRUE(twbmr::SameText(sa.str(), sb.str()));
}

TEST(IdentifyCli, TheShippedRobotLogIsReproducedByTwbmrLogInTheRobotsLayout) {
  // configs/logs/robot.csv: the worked example's log, in its firmware's columns and units.
  const std::string out = testing::TempDir() + "robot.csv";
  const Result r = RunTwbmr("log configs/identify_robot_log.yaml --columns-of configs/identify_robot_log.yaml --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream a(out), b(kSource + "/configs/logs/robot.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str().substr(0, sa.str().find('\n')),
            "time_s,pitch_deg,speed_mps,pitch_rate_dps,yaw_rate_dps,torque_left_Nm,torque_right_Nm");
  EXPECT_TRUE(twbmr::SameText(sa.str(), sb.str()));
}

TEST(IdentifyCli, AJobOfOnlyPlantAndIdentifyEstimatesTheRobotThatMadeTheLog) {
  // configs/identify_from_log.yaml has no scenarios and no gains; its log
  // comes from a robot with m_p 30 kg, c 0.9 and J 0.03 (configs/identify.yaml).
  const std::string out = testing::TempDir() + "identified_from_log.yaml";
  const Result r = RunTwbmr("identify configs/identify_from_log.yaml --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const YAML::Node p = YAML::LoadFile(out)["parameters"];
  const std::pair<const char*, double> truth[] = {{"m_p", 30}, {"c", 0.9}, {"J", 0.03}};
  for (const auto& [name, value] : truth) {
    const double estimate = p[name]["value"].as<double>(), std = p[name]["std"].as<double>();
    EXPECT_LT(std::abs(estimate - value), 3 * std) << name;
    EXPECT_LT(std::abs(estimate - value), 0.005 * value) << name;
  }
  // Other commands still need scenarios, and say so.
  const Result sim = RunTwbmr("report configs/identify_from_log.yaml --gains reports/paper/gains.yaml --out " +
                              FreshDir("no_scenarios_report"));
  EXPECT_EQ(sim.status, 2);
  EXPECT_NE(sim.output.find("identify_from_log.yaml: scenarios: missing required key"), std::string::npos) << sim.output;
}

TEST(IdentifyCli, WritesEstimatesWithUncertaintiesAndAPlantOthersCanRead) {
  const std::string out = testing::TempDir() + "identified.yaml";
  const std::string report = testing::TempDir() + "identify_report";
  const Result r = RunTwbmr("identify configs/identify.yaml --out " + out + " --report " + report);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("I_B is poorly determined"), std::string::npos) << r.output;
  const YAML::Node y = YAML::LoadFile(out);
  const double m_p = y["parameters"]["m_p"]["value"].as<double>();
  EXPECT_NEAR(m_p, 30, 0.3);
  EXPECT_GT(y["parameters"]["m_p"]["std"].as<double>(), 0);
  EXPECT_DOUBLE_EQ(y["plant"]["m_p"].as<double>(), m_p);
  EXPECT_TRUE(fs::exists(report + "/report.md"));
  EXPECT_TRUE(fs::exists(report + "/data/fit.csv"));
  // The identified plant feeds the other commands.
  const Result s = RunTwbmr("simulate configs/paper.yaml --plant " + out + " --scenario balance");
  EXPECT_EQ(s.status, 0) << s.output;
}

TEST(IdentifyCli, NonIdentifiableSetExitsOneAndWritesNothing) {
  const std::string job = testing::TempDir() + "nonid.yaml";
  std::ifstream in(kSource + "/configs/identify.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto a = text.find("  free:\n");
  const auto b = text.find("  noise:", a);
  text = text.substr(0, a) +
         "  free:\n    I_A: {initial: 0.01, lower: 0, upper: 1}\n    I_C: {initial: 0.01, lower: 0, upper: 1}\n"
         "    K: {initial: 0.01, lower: 0, upper: 1}\n" +
         text.substr(b);
  text = text.replace(text.find("log: logs/excited.csv"), 21, "log: " + kSource + "/configs/logs/excited.csv");
  std::ofstream(job) << text;
  const std::string out = testing::TempDir() + "nonid_out.yaml";
  fs::remove(out);
  const Result r = RunTwbmr("identify " + job + " --out " + out);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("not identifiable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("K, I_A and I_C"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
