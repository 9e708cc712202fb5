// twbmr log and twbmr identify as a user runs them, end to end.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/apps/run_twbmr.h"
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
  EXPECT_TRUE(sa.str() == sb.str());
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
