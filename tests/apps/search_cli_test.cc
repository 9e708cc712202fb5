// A tuning's search as a user sees it: the starts' spread (starts.csv), a
// tuning over seeds (tune --seeds) and the comparison of tuned controllers
// (twbmr compare); and the verdicts of a verification (twbmr robustness).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/apps/run_twbmr.h"
#include "tests/csv_table.h"

namespace {

using namespace twbmr_test;
using twbmr::CsvTable;
using twbmr::ReadCsvTable;

const std::string kSmall = kSource + "/tests/data/tune_small.yaml";

std::string FreshDir(const std::string& name) {
  const std::string dir = testing::TempDir() + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::size_t Column(const CsvTable& t, const std::string& name) {
  const auto at = std::find(t.header.begin(), t.header.end(), name);
  EXPECT_NE(at, t.header.end()) << name;
  return static_cast<std::size_t>(at - t.header.begin());
}

TEST(Search, SuccessiveHalvingRacesTheStartsWithinTheStagesBudget) {
  const std::string dir = FreshDir("search_halving");
  const Result r = RunTwbmr("tune " + kSmall + " --no-report --threads 2 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("stage balancing: 4 starts, best "), std::string::npos) << r.output;
  const CsvTable starts = ReadCsvTable(dir + "/starts.csv");
  ASSERT_EQ(starts.rows.size(), 4u);
  // 4 starts: round 0 all, round 1 the better 2, round 2 the best of those: two starts
  // ran 1 round, one 2 and the survivor 3.
  std::vector<int> rounds;
  for (const auto& row : starts.rows) rounds.push_back(std::stoi(row[Column(starts, "rounds")]));
  std::sort(rounds.begin(), rounds.end());
  EXPECT_EQ(rounds, (std::vector<int>{1, 1, 2, 3}));
  // The survivor of the last round is the stage's best; every start's best is
  // the least cost of its own rows in the history.
  const CsvTable history = ReadCsvTable(dir + "/history.csv");
  std::map<int, double> least;
  for (const auto& row : history.rows) {
    const int s = std::stoi(row[Column(history, "start")]);
    const double c = std::stod(row[Column(history, "cost")]);
    least[s] = least.count(s) ? std::min(least[s], c) : c;
  }
  double best = INFINITY;
  for (const auto& row : starts.rows) {
    const int s = std::stoi(row[Column(starts, "start")]);
    EXPECT_EQ(std::stod(row[Column(starts, "best_cost")]), least.at(s)) << s;
    best = std::min(best, least.at(s));
    if (row[Column(starts, "rounds")] == "3") {
      EXPECT_EQ(row[Column(starts, "is_best")], "1");
    }
  }
  EXPECT_EQ(YAML::LoadFile(dir + "/gains.yaml")["cost"].as<double>(), best);
  // The stage spends at most its budget: 4 starts x (60 + 40).
  EXPECT_LE(history.rows.size(), 400u);
  EXPECT_GT(history.rows.size(), 200u);
}

TEST(Search, TheRacedStartsGiveTheSameSetForAnyThreadAndLaneCount) {
  std::string gains;
  for (const std::string args : {"--threads 1 --lanes 1", "--threads 2", "--threads 1", "--threads 2 --lanes 2"}) {
    const std::string dir = FreshDir("search_same");
    const Result r = RunTwbmr("tune " + kSmall + " --quiet --no-report " + args + " --out " + dir);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string g = YAML::Dump(YAML::LoadFile(dir + "/gains.yaml")["gains"]);
    if (gains.empty()) gains = g;
    EXPECT_EQ(g, gains) << args;
  }
}

TEST(Search, TuneSeedsKeepsTheBestAndTabulatesEverySeed) {
  const std::string dir = FreshDir("search_seeds");
  const Result r = RunTwbmr("tune " + kSmall + " --seeds 3 --quiet --no-report --threads 2 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("3 seeds: best "), std::string::npos) << r.output;
  const CsvTable seeds = ReadCsvTable(dir + "/seeds.csv");
  ASSERT_EQ(seeds.rows.size(), 3u);
  double least = INFINITY;
  std::string best_seed;
  for (const auto& row : seeds.rows) {
    const std::string seed = row[Column(seeds, "seed")];
    // Each seed's own tuning, in its own folder, with the cost the table gives.
    const YAML::Node own = YAML::LoadFile(dir + "/seeds/seed_" + seed + "/gains.yaml");
    EXPECT_EQ(own["cost"].as<double>(), std::stod(row[Column(seeds, "final_cost")])) << seed;
    EXPECT_EQ(own["seed"].as<std::string>(), seed);
    if (own["cost"].as<double>() < least) least = own["cost"].as<double>(), best_seed = seed;
  }
  EXPECT_EQ(seeds.rows.front()[Column(seeds, "seed")], "3");  // the job's tuning.seed first
  const YAML::Node kept = YAML::LoadFile(dir + "/gains.yaml");
  EXPECT_EQ(kept["cost"].as<double>(), least);
  EXPECT_EQ(kept["seed"].as<std::string>(), best_seed);
  for (const auto& row : seeds.rows) {
    EXPECT_EQ(row[Column(seeds, "is_best")], row[Column(seeds, "seed")] == best_seed ? "1" : "0");
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/starts.csv"));
}

TEST(Search, CompareTunesEachControllerAndTestsTheirDifference) {
  const std::string dir = FreshDir("search_compare");
  const Result r = RunTwbmr("compare " + kSmall + " --controllers ftsmc,hsmc --seeds 3 --scenarios balance --quiet --threads 2 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  // HSMC has no terminal terms: its sets hold c2 and c4 at 0, FTSMC's do not.
  for (const char* seed : {"3", "4", "5"}) {
    const YAML::Node h = YAML::LoadFile(dir + "/hsmc/seeds/seed_" + std::string(seed) + "/gains.yaml")["gains"];
    EXPECT_EQ(h["c2"].as<double>(), 0);
    EXPECT_EQ(h["c4"].as<double>(), 0);
    const YAML::Node f = YAML::LoadFile(dir + "/ftsmc/seeds/seed_" + std::string(seed) + "/gains.yaml")["gains"];
    EXPECT_GT(f["c4"].as<double>(), 0);
  }
  // U from the values in compare.csv, counted pair by pair, is the summary's.
  const CsvTable values = ReadCsvTable(dir + "/compare.csv");
  const YAML::Node summary = YAML::LoadFile(dir + "/compare.yaml");
  for (const std::string metric : {"cost", "balance.settle_alpha", "balance.overshoot_alpha"}) {
    std::vector<double> a, b;
    for (const auto& row : values.rows) (row[0] == "ftsmc" ? a : b).push_back(std::stod(row[Column(values, metric)]));
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    double u = 0;
    for (double x : a) {
      for (double y : b) u += x > y ? 1 : x == y ? 0.5 : 0;
    }
    EXPECT_EQ(summary["metrics"][metric]["mann_whitney_u"].as<double>(), u) << metric;
    const double p = summary["metrics"][metric]["p"].as<double>();
    EXPECT_GT(p, 0);
    EXPECT_LE(p, 1);
    std::vector<double> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(summary["metrics"][metric]["ftsmc"]["median"].as<double>(), sorted[1]) << metric;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/compare.md"));
}

}  // namespace

namespace {

// The small verification job with its one requirement replaced.
std::string RobustJobAsking(const std::string& name, const std::string& requirement) {
  std::string text;
  {
    std::ifstream in(kSource + "/tests/data/robust_small.yaml");
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("file: identified_example.yaml", "file: " + kSource + "/tests/data/identified_example.yaml");
  replace("settle_all: {max: 5.9, probability: 0.95}", requirement);
  const std::string path = testing::TempDir() + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// A verdict is the exit status: 0 met (the Wilson interval at or above p), 1
// not met (below p), 3 undecided (straddling p: more samples would tell).
TEST(Verdicts, RobustnessExitsWithItsVerdict) {
  // Every one of the 40 samples settles by 100 s: the interval is 0.91 to 1.
  const Result met = RunTwbmr("robustness " + RobustJobAsking("asks_08", "settle_all: {max: 100, probability: 0.8}") + " --quiet");
  EXPECT_EQ(met.status, 0) << met.output;
  EXPECT_NE(met.output.find("| 0.8 | met |"), std::string::npos) << met.output;
  const Result undecided = RunTwbmr("robustness " + RobustJobAsking("asks_095", "settle_all: {max: 100, probability: 0.95}") + " --quiet");
  EXPECT_EQ(undecided.status, 3) << undecided.output;
  EXPECT_NE(undecided.output.find("undecided: raise --samples"), std::string::npos) << undecided.output;
  // No set settles in 1 ms.
  const Result unmet = RunTwbmr("robustness " + RobustJobAsking("asks_never", "settle_all: {max: 0.001, probability: 0.5}") + " --quiet");
  EXPECT_EQ(unmet.status, 1) << unmet.output;
  EXPECT_NE(unmet.output.find("NOT met (0 of 40 samples"), std::string::npos) << unmet.output;
  // Asked of every sample (probability 1): met only when all meet it.
  const Result every = RunTwbmr("robustness " + RobustJobAsking("asks_all", "settle_all: {max: 100, probability: 1}") + " --quiet");
  EXPECT_EQ(every.status, 0) << every.output;
}

}  // namespace
