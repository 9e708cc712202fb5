// The twbmr executable as a user runs it: check and its regression records.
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

// check --init starts a regression file for a user's own job: the record
// passes as written, drifts when the robot changes, and a record written by
// hand without recorded: fails until --update records it.
TEST(Cli, CheckInitRecordsAJobThatCheckThenHoldsItTo) {
  const std::string dir = FreshDir("check_init");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/job.yaml") << ReadAll(kSource + "/tests/data/tune_small.yaml");
  const std::string file = dir + "/regression.yaml";
  const Result init = RunTwbmr("check " + file + " --init " + dir + "/job.yaml");
  ASSERT_EQ(init.status, 0) << init.output;
  EXPECT_NE(ReadAll(file).find("job: job.yaml"), std::string::npos) << ReadAll(file);
  EXPECT_EQ(RunTwbmr("check " + file).status, 0);
  const Result again = RunTwbmr("check " + file + " --init " + dir + "/job.yaml");
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("a record named 'job' is there already"), std::string::npos) << again.output;

  std::string job = ReadAll(dir + "/job.yaml");
  job.replace(job.find("gains: {kx: 0.72"), 16, "plant: {c: 0.8}\ngains: {kx: 0.72");
  std::ofstream(dir + "/job.yaml") << job;
  const Result drift = RunTwbmr("check " + file);
  EXPECT_EQ(drift.status, 1) << drift.output;
  EXPECT_NE(drift.output.find("DRIFTED"), std::string::npos) << drift.output;

  std::ofstream(dir + "/by_hand.yaml") << "records:\n  - name: mine\n    job: job.yaml\n"
                                          "    cost: {scenarios: [balance], terms: {settle_all: 1}}\n";
  const Result unrecorded = RunTwbmr("check " + dir + "/by_hand.yaml");
  EXPECT_EQ(unrecorded.status, 1) << unrecorded.output;
  EXPECT_NE(unrecorded.output.find("NOT RECORDED (run --update)"), std::string::npos) << unrecorded.output;
  EXPECT_EQ(RunTwbmr("check " + dir + "/by_hand.yaml --update").status, 0);
  EXPECT_EQ(RunTwbmr("check " + dir + "/by_hand.yaml").status, 0);
  EXPECT_NE(ReadAll(dir + "/by_hand.yaml").find("balance.peak_torque:"), std::string::npos);
}

// A regression file over a copy of the paper job, recorded with --update.
std::string RecordedCopy(const std::string& dir, const std::string& job_text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/job.yaml") << job_text;
  std::ofstream(dir + "/regression.yaml")
      << "records:\n  - name: start\n    job: job.yaml\n"
         "    cost: {scenarios: [balance], terms: {settle_all: 1, itae_alpha: 1}}\n"
         "    recorded: {cost: 0, metrics: {balance.overshoot_alpha: 0}}\n"
         "    tolerance: {rel: 1e-9, abs: 0}\n";
  EXPECT_EQ(RunTwbmr("check " + dir + "/regression.yaml --update").status, 0);
  return dir + "/regression.yaml";
}

std::string Replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos);
  return s.replace(at, from.size(), to);
}

TEST(Cli, CheckPassesUnchangedAndCatchesAPerturbedGainOrPlant) {
  const std::string paper = ReadAll(kSource + "/configs/paper.yaml");
  const std::string dir = testing::TempDir() + "check_case";
  const std::string file = RecordedCopy(dir, paper);
  Result r = RunTwbmr("check " + file);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("check: 2 passed, 0 failed"), std::string::npos) << r.output;

  std::ofstream(dir + "/job.yaml") << Replaced(paper, "k2: 1.04", "k2: 1.0401");
  r = RunTwbmr("check " + file);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("DRIFTED"), std::string::npos);

  std::ofstream(dir + "/job.yaml") << Replaced(paper, "m_p: 27,", "m_p: 27.01,");
  EXPECT_EQ(RunTwbmr("check " + file).status, 1);
}

TEST(Cli, CheckHonoursItsToleranceAtTheEdge) {
  const std::string paper = ReadAll(kSource + "/configs/paper.yaml");
  const std::string dir = testing::TempDir() + "check_edge";
  const std::string file = RecordedCopy(dir, paper);
  std::string text = ReadAll(file);
  // Move the recorded cost by 1e-6 relative: inside rel 2e-6, outside rel 5e-7.
  const auto at = text.find("cost: ", text.find("recorded:"));
  const auto end = text.find('\n', at);
  const double cost = std::stod(text.substr(at + 6, end - at - 6));
  std::ostringstream moved;
  moved.precision(17);
  moved << cost * (1 + 1e-6);
  text.replace(at + 6, end - at - 6, moved.str());
  std::ofstream(file) << Replaced(text, "rel: 1.0e-09", "rel: 2e-06");
  EXPECT_EQ(RunTwbmr("check " + file).status, 0);
  std::ofstream(file) << Replaced(text, "rel: 1.0e-09", "rel: 5e-07");
  EXPECT_EQ(RunTwbmr("check " + file).status, 1);
}

TEST(Cli, ShippedRegressionRecordsHold) {
  const Result r = RunTwbmr("check " + kSource + "/configs/regression.yaml");
  EXPECT_EQ(r.status, 0) << r.output;
}

}  // namespace
