// The twbmr executable as a user runs it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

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

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Cli, TuneWritesIdenticalGainsWithOneAndTwoThreads) {
  const std::string a = testing::TempDir() + "tune_t1", b = testing::TempDir() + "tune_t2";
  const std::string job = kSource + "/tests/data/tune_small.yaml";
  ASSERT_EQ(RunTwbmr("tune " + job + " --quiet --threads 1 --out " + a).status, 0);
  ASSERT_EQ(RunTwbmr("tune " + job + " --quiet --threads 2 --out " + b).status, 0);
  const std::string ga = ReadAll(a + "/gains.yaml");
  EXPECT_NE(ga.find("gains: {kx: "), std::string::npos);
  EXPECT_NE(ga.find("interrupted: false"), std::string::npos);
  EXPECT_EQ(ga, ReadAll(b + "/gains.yaml"));
  EXPECT_EQ(ReadAll(a + "/history.csv"), ReadAll(b + "/history.csv"));
  // The written set simulates: it is a gain file of SPEC §8.
  EXPECT_EQ(RunTwbmr("simulate " + job + " --gains " + a + "/gains.yaml").status, 0);
}

TEST(Cli, InfeasibleTuningSaysNoStabilisingSetAndExitsOne) {
  const std::string out = testing::TempDir() + "tune_infeasible";
  std::filesystem::remove_all(out);
  const Result r = RunTwbmr("tune " + kSource + "/tests/data/tune_infeasible.yaml --quiet --out " + out);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no stabilising gain set was found"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/gains.yaml"));
}

TEST(Cli, SigintDuringTuneLeavesAValidInterruptedGainSet) {
  const std::string out = testing::TempDir() + "tune_sigint";
  std::filesystem::remove_all(out);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(kExe.c_str(), kExe.c_str(), "tune", (kSource + "/configs/paper.yaml").c_str(), "--quiet", "--threads", "2",
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  sleep(2);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string g = ReadAll(out + "/gains.yaml");
  EXPECT_NE(g.find("interrupted: true"), std::string::npos) << g;
  EXPECT_EQ(RunTwbmr("simulate " + kSource + "/configs/paper.yaml --gains " + out + "/gains.yaml").status, 0);
}

}  // namespace
