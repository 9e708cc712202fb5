// twbmr log and twbmr identify as a user runs them, end to end.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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


// The consider job (tests/data/identify_consider.yaml) in a fresh folder
// with its log, the job's text changed by edit.
std::string ConsiderRun(const std::string& name, const std::string& from, const std::string& to) {
  const std::string dir = FreshDir(name);
  fs::create_directories(dir);
  std::ifstream in(kSource + "/tests/data/identify_consider.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string job = text.str();
  if (!from.empty()) {
    const std::size_t at = job.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    job.replace(at, from.size(), to);
  }
  std::ofstream(dir + "/job.yaml") << job;
  EXPECT_EQ(RunTwbmr("log " + dir + "/job.yaml --out " + dir + "/consider_log.csv").status, 0);
  const Result r = RunTwbmr("identify " + dir + "/job.yaml --out " + dir + "/id.yaml");
  EXPECT_EQ(r.status, 0) << r.output;
  return dir;
}

// A 44 kg robot with I_A, I_C and K fixed 16 %, 20 % and 12 % off: with
// them as consider parameters, every estimate is within 3 of its total std
// of the truth; the noise's std alone leaves J and I_B many stds away.
TEST(IdentifyCli, ConsideredParametersGiveStdsThatCoverTheTruth) {
  const std::string dir = ConsiderRun("consider", "", "");
  const YAML::Node id = YAML::LoadFile(dir + "/id.yaml");
  const std::map<std::string, double> truth = {{"m_p", 44}, {"c", 1.7}, {"J", 0.045}, {"I_B", 1.3}};
  double worst_noise_only = 0;
  for (const auto& [name, value] : truth) {
    const double estimate = id["parameters"][name]["value"].as<double>();
    const double total = id["parameters"][name]["std"].as<double>();
    const double noise = id["consider"]["std_parts"][name]["noise"].as<double>();
    const double consider = id["consider"]["std_parts"][name]["consider"].as<double>();
    EXPECT_NEAR(total * total, noise * noise + consider * consider, 1e-9 * total * total) << name;
    EXPECT_LE(std::abs(estimate - value), 3 * total) << name << " = " << estimate << " +- " << total;
    worst_noise_only = std::max(worst_noise_only, std::abs(estimate - value) / noise);
  }
  EXPECT_GT(worst_noise_only, 3) << "the test needs fixed parameters whose errors the noise's std does not cover";
}

// The consider covariance's S (d estimate / d K from the residuals'
// Jacobians at the solution) against the estimates of a second fit with K
// held 1 % higher: the finite difference of the solution itself.
TEST(IdentifyCli, TheSensitivityIsTheFiniteDifferenceOfTheEstimates) {
  const std::string base = ConsiderRun("consider_base", "", "");
  const std::string moved = ConsiderRun("consider_moved", "K: 0.0132,", "K: 0.013332,");
  const YAML::Node a = YAML::LoadFile(base + "/id.yaml"), b = YAML::LoadFile(moved + "/id.yaml");
  for (const char* name : {"m_p", "J", "I_B", "c"}) {
    const double S = a["consider"]["sensitivity"][name]["K"].as<double>();
    const double fd = (b["parameters"][name]["value"].as<double>() - a["parameters"][name]["value"].as<double>()) / 0.000132;
    EXPECT_NEAR(fd, S, 0.05 * std::abs(S) + 1e-9) << name;
  }
}

// Without consider, identify names the CAD value the estimates depend on most.
TEST(IdentifyCli, WithoutConsiderTheFixedParameterTheEstimatesDependOnMostIsNamed) {
  const std::string dir = ConsiderRun("consider_none", "  consider:\n    I_A: {std: 0.0012}\n    I_C: {std: 0.0005}\n    K:   {relative: {std: 0.2}}\n", "");
  const YAML::Node id = YAML::LoadFile(dir + "/id.yaml");
  EXPECT_FALSE(id["consider"]);
  std::string warnings;
  for (const YAML::Node& w : id["warnings"]) warnings += w.as<std::string>() + "\n";
  const bool named = warnings.find("depend most on the fixed I_A") != std::string::npos ||
                     warnings.find("depend most on the fixed I_C") != std::string::npos ||
                     warnings.find("depend most on the fixed K") != std::string::npos;
  EXPECT_TRUE(named) << warnings;
}

}  // namespace
