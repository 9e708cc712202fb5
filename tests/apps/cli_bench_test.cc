// The twbmr executable as a user runs it: bench.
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

// The number on the line "key: number" of twbmr's output; nan when absent.
double Figure(const std::string& output, const std::string& key) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ": ", 0) == 0) return std::stod(line.substr(key.size() + 2));
  }
  return std::nan("");
}

// The figures against the job (10 s at Ts = 1 ms is 10001 rows a run) and
// against the process's own running time as this test measures it.
TEST(Cli, BenchCountsTheStepsItTimes) {
  const auto start = std::chrono::steady_clock::now();
  const Result r = RunTwbmr("bench " + kSource + "/configs/paper.yaml --repeat 3");
  const double process = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Figure(r.output, "samples"), 3 * 10001);
  EXPECT_EQ(Figure(r.output, "runs"), 3);
  // The timed loop is part of the process: no longer than it, so at least
  // the rows over the process's time per second.
  const double seconds = Figure(r.output, "seconds");
  EXPECT_LE(seconds, process);
  EXPECT_GE(Figure(r.output, "steps_per_second"), 0.99 * 3 * 10001 / process);
  // The figures are one timing said three ways, each to its printed digits:
  // seconds to 1e-4, ms_per_run to 5 significant digits.
  const double ms_per_run = Figure(r.output, "ms_per_run");
  EXPECT_NEAR(seconds, 3 * ms_per_run / 1000, 1e-4);
  EXPECT_NEAR(Figure(r.output, "steps_per_second"), 3 * 10001 / (3 * ms_per_run / 1000),
              2e-4 * Figure(r.output, "steps_per_second"));
  const double mib = Figure(r.output, "peak_memory_mib");
  EXPECT_GT(mib, 1);     // the process itself
  EXPECT_LT(mib, 1024);  // and no run kept in memory
}

// The search benchmark: every run spends the problem's budget exactly, and
// the summary's median and spread are those of the runs it lists.
TEST(Cli, SearchBenchRunsEveryStrategyAtTheSameBudgetAndSummarisesTheRuns) {
  const std::string out = testing::TempDir() + "/search_bench";
  std::filesystem::remove_all(out);
  const Result r = RunTwbmr("bench --search " + kSource + "/tests/data/search_small.yaml --threads 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream runs(out + "/runs.csv");
  std::string line;
  const CsvTable table = ParseCsvTable(std::string(std::istreambuf_iterator<char>(runs), {}));
  ASSERT_EQ(table.header.size() >= 5 ? table.header[4] : "", "cost");
  std::map<std::string, std::vector<double>> costs;
  for (const std::vector<std::string>& cell : table.rows) {
    EXPECT_EQ(cell[3], "300") << cell[0];  // the problem's budget, whatever the strategy
    costs[cell[0] + "," + cell[1]].push_back(std::stod(cell[4]));
  }
  EXPECT_EQ(table.rows.size(), 2u * 2 * 2);  // problems x strategies x seeds
  int summarised = 0;
  for (const std::vector<std::string>& cell : ReadCsvTable(out + "/summary.csv").rows) {
    std::vector<double> c = costs.at(cell[0] + "," + cell[1]);
    std::sort(c.begin(), c.end());
    EXPECT_DOUBLE_EQ(std::stod(cell[3]), 0.5 * (c[0] + c[1])) << cell[0];  // median of two
    EXPECT_DOUBLE_EQ(std::stod(cell[4]), c[0]);
    EXPECT_DOUBLE_EQ(std::stod(cell[5]), c[1]);
    ++summarised;
  }
  EXPECT_EQ(summarised, 4);
  EXPECT_TRUE(std::filesystem::exists(out + "/convergence_small_bound.png"));
}

// The bench times the fits `twbmr identify` makes: the same iterations as
// the identification's own result file says, by each method, and no more
// time than its process took.
TEST(Cli, BenchTimesBothIdentificationMethodsOnTheWholeLog) {
  const auto start = std::chrono::steady_clock::now();
  const Result r = RunTwbmr("bench configs/identify.yaml --identify");
  const double process = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Figure(r.output, "samples"), 10001);  // configs/logs/excited.csv: 10 s at 1 kHz
  double total = 0;
  for (const char* method : {"equation_error", "multiple_shooting"}) {
    const std::string job = testing::TempDir() + std::string("identify_") + method + ".yaml";
    std::string text = ReadAll(kSource + "/configs/identify.yaml");
    text.replace(text.find("method: equation_error"), 22, std::string("method: ") + method);
    text.replace(text.find("log: logs/excited.csv"), 21, "log: " + kSource + "/configs/logs/excited.csv");
    std::ofstream(job) << text;
    const std::string out = testing::TempDir() + std::string("identified_") + method + ".yaml";
    ASSERT_EQ(RunTwbmr("identify " + job + " --quiet --out " + out).status, 0) << method;
    const YAML::Node result = YAML::LoadFile(out);
    EXPECT_EQ(Figure(r.output, std::string(method) + "_iterations"), result["fit"]["iterations"].as<int>()) << method;
    total += Figure(r.output, std::string(method) + "_seconds");
  }
  EXPECT_GT(total, 0);
  EXPECT_LE(total, process);
}

}  // namespace
