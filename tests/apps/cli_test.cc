// The twbmr executable as a user runs it.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace {

const std::string kExe = TWBMR_EXE;
const std::string kSource = TWBMR_SOURCE_DIR;

struct Result {
  int status;
  std::string output;
};

Result RunTwbmr(const std::string& args) {
  const std::string cmd = kExe + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int rc = pclose(pipe);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc), out};
}

TEST(Cli, SimulateWritesTheCsvAndPrintsMetrics) {
  const std::string out = testing::TempDir() + "cli_balance.csv";
  const Result r = RunTwbmr("simulate " + kSource + "/configs/paper.yaml --scenario balance --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("settle_alpha"), std::string::npos);
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,beta,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R,e_x,e_y,e_beta");
  int lines = 1;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 10002);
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

TEST(Cli, BenchPrintsStepsPerSecond) {
  const Result r = RunTwbmr("bench " + kSource + "/configs/paper.yaml --repeat 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("steps_per_second: "), std::string::npos);
}

}  // namespace
