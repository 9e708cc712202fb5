// The twbmr executable as a user runs it.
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
  EXPECT_EQ(header, "t,x,y,beta,alpha,v,alpha_dot,beta_dot,u1,u2,T_L,T_R,e_x,e_y,e_beta,x_d,y_d,beta_d");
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
  const auto printed = [&](const std::string& name) {
    const auto at = r.output.find("\n" + name + " ");
    return at == std::string::npos ? -1.0 : std::stod(r.output.substr(at + name.size() + 2));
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

// The template is a job: it simulates, and its stage tunes.
TEST(Cli, TheTemplateIsAJobThatSimulatesAndTunes) {
  const std::string dir = FreshDir("template_job");
  std::filesystem::create_directories(dir);
  const Result t = RunTwbmr("template");
  ASSERT_EQ(t.status, 0) << t.output;
  std::ofstream(dir + "/job.yaml") << t.output;
  const Result sim = RunTwbmr("simulate " + dir + "/job.yaml");
  EXPECT_EQ(sim.status, 0) << sim.output;
  EXPECT_NE(sim.output.find("scenario balance: completed"), std::string::npos) << sim.output;
  const Result tune = RunTwbmr("tune " + dir + "/job.yaml --quiet --no-report --stop-after 30 --out " + dir + "/out");
  EXPECT_EQ(tune.status, 130) << tune.output;
  EXPECT_NE(ReadAll(dir + "/out/gains.yaml").find("interrupted: true"), std::string::npos);
}

// The template's own tuning gives a set that settles in every scenario it
// names, with a torque that does not chatter: the whole tuning, run.
TEST(Cli, TheTemplatesTuningSettlesEveryScenarioWithoutChatter) {
  const std::string dir = FreshDir("template_tuned");
  std::filesystem::create_directories(dir);
  const Result t = RunTwbmr("template");
  ASSERT_EQ(t.status, 0) << t.output;
  std::ofstream(dir + "/job.yaml") << t.output;
  const Result tune = RunTwbmr("tune " + dir + "/job.yaml --quiet --no-report --threads 2 --out " + dir + "/out");
  ASSERT_EQ(tune.status, 0) << tune.output;
  const YAML::Node job = YAML::LoadFile(dir + "/job.yaml");
  const YAML::Node metrics = YAML::LoadFile(dir + "/out/gains.yaml")["metrics"];
  ASSERT_EQ(metrics.size(), job["scenarios"].size());
  for (const YAML::Node& sc : job["scenarios"]) {
    const std::string name = sc["name"].as<std::string>();
    const YAML::Node m = metrics[name];
    EXPECT_EQ(m["outcome"].as<std::string>(), "completed") << name;
    // settle_all is the run's end when a signal never enters its band.
    EXPECT_LT(m["settle_all"].as<double>(), sc["duration"].as<double>()) << name;
    // A set chattering at +-20 N m for the run changes u1 by tens of kN m/s.
    EXPECT_LT(m["chatter_u1"].as<double>(), 300) << name;
  }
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
  EXPECT_GT(seconds, 0);
  EXPECT_LE(seconds, process);
  EXPECT_GE(Figure(r.output, "steps_per_second"), 0.99 * 3 * 10001 / process);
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
  // And on a second run: byte for byte (gains.yaml has no timestamp).
  const std::string c = testing::TempDir() + "tune_t2_again";
  ASSERT_EQ(RunTwbmr("tune " + job + " --quiet --threads 2 --out " + c).status, 0);
  EXPECT_EQ(ga, ReadAll(c + "/gains.yaml"));
  // The written set simulates: it is a gain file of docs/model.md §8.
  EXPECT_EQ(RunTwbmr("simulate " + job + " --gains " + a + "/gains.yaml").status, 0);
}

TEST(Cli, ResumedTuneReplaysTheCheckpointAndEndsWithTheUninterruptedGains) {
  const std::string job = kSource + "/tests/data/tune_small.yaml";
  const std::string whole = testing::TempDir() + "tune_whole", cut = testing::TempDir() + "tune_cut";
  std::filesystem::remove_all(cut);
  ASSERT_EQ(RunTwbmr("tune " + job + " --quiet --threads 2 --out " + whole).status, 0);
  // Interrupted after 150 evaluations, as SIGINT would.
  const Result stopped = RunTwbmr("tune " + job + " --quiet --threads 2 --stop-after 150 --out " + cut);
  ASSERT_EQ(stopped.status, 130) << stopped.output;
  EXPECT_NE(ReadAll(cut + "/gains.yaml").find("interrupted: true"), std::string::npos);
  // Every evaluation finished before the stop is in the checkpoint (with two
  // threads, one or two more than 150 finish as the stop spreads).
  const std::string checkpoint = ReadAll(cut + "/checkpoint.csv");
  const long finished = std::count(checkpoint.begin(), checkpoint.end(), '\n') - 2;  // less signature and header
  EXPECT_GE(finished, 150);
  EXPECT_LE(finished, 152);
  const Result resumed = RunTwbmr("tune " + job + " --quiet --threads 1 --resume " + cut);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  // The finished evaluations were replayed, not simulated again.
  EXPECT_NE(resumed.output.find("(" + std::to_string(finished) + " replayed from the checkpoint)"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(ReadAll(cut + "/gains.yaml"), ReadAll(whole + "/gains.yaml"));
  EXPECT_EQ(ReadAll(cut + "/history.csv"), ReadAll(whole + "/history.csv"));
  // A checkpoint is tied to its job and seed.
  const Result other = RunTwbmr("tune " + job + " --quiet --seed 99 --resume " + cut);
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.output.find("checkpoint.csv:1: the checkpoint is of another job or seed"), std::string::npos) << other.output;
}

// Resuming a finished run replays all of it: even with --stop-after, the
// finished result is written again, never a worse interrupted one.
TEST(Cli, AResumeOfAFinishedRunNeverMakesItWorse) {
  const std::string out = FreshDir("tune_finished_resume");
  const std::string job = kSource + "/tests/data/tune_small.yaml";
  ASSERT_EQ(RunTwbmr("tune " + job + " --quiet --no-report --out " + out).status, 0);
  const std::string finished = ReadAll(out + "/gains.yaml");
  const Result again = RunTwbmr("tune " + job + " --quiet --no-report --resume " + out + " --stop-after 5");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("(400 replayed from the checkpoint)"), std::string::npos) << again.output;
  EXPECT_EQ(ReadAll(out + "/gains.yaml"), finished);
}

TEST(Cli, InfeasibleTuningSaysNoStabilisingSetAndExitsOne) {
  const std::string out = FreshDir("tune_infeasible");
  const Result r = RunTwbmr("tune " + kSource + "/tests/data/tune_infeasible.yaml --quiet --out " + out);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no stabilising gain set was found"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/gains.yaml"));
}

// A tune of the paper job into a fresh out, running in the background.
pid_t StartPaperTune(const std::string& out, const char* threads) {
  std::filesystem::remove_all(out);
  const pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(kExe.c_str(), kExe.c_str(), "tune", (kSource + "/configs/paper.yaml").c_str(), "--quiet", "--threads", threads,
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Sends sig to a tune of the paper job after two seconds; returns its exit
// status and leaves its output in out.
int InterruptedTune(const std::string& out, int sig) {
  const pid_t pid = StartPaperTune(out, "2");
  sleep(2);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Cli, SigintAndSigtermDuringTuneLeaveAValidInterruptedGainSet) {
  for (const auto& [sig, status] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    const std::string out = testing::TempDir() + "tune_signal_" + std::to_string(sig);
    EXPECT_EQ(InterruptedTune(out, sig), status);
    const std::string g = ReadAll(out + "/gains.yaml");
    EXPECT_NE(g.find("interrupted: true"), std::string::npos) << g;
    EXPECT_EQ(RunTwbmr("simulate " + kSource + "/configs/paper.yaml --gains " + out + "/gains.yaml").status, 0);
  }
}

// A job whose every run is 900 s of 100 substeps a sample (about a minute
// and a half of work): a stop must not wait for the end of one.
std::string LongRunJob(const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::string job = ReadAll(kSource + "/tests/data/tune_small.yaml");
  job.replace(job.find("duration: 4"), 11, "duration: 900\n    controller: {substeps: 100}");
  std::ofstream(dir + "/job.yaml") << job;
  return dir + "/job.yaml";
}

// Starts `twbmr ARGS...` in the background, sends sig after `after_ms`, and
// returns its exit status, or -1 when it had not ended `bound_s` seconds
// after the signal (it is then killed).
int StatusAfterSignal(const std::vector<std::string>& args, int sig, int after_ms, int bound_s) {
  const pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    std::vector<char*> argv = {const_cast<char*>(kExe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kExe.c_str(), argv.data());
    _exit(127);
  }
  usleep(after_ms * 1000);
  kill(pid, sig);
  int status = 0;
  for (int waited_ms = 0; waited_ms < bound_s * 1000; waited_ms += 10) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    usleep(10000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

int FilesIn(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(Cli, SigintInsideALongSimulateEndsItAtOnceLeavingNoTemporaryFile) {
  const std::string dir = FreshDir("simulate_long_sigint");
  const std::string job = LongRunJob(dir);
  std::filesystem::create_directories(dir + "/out");
  EXPECT_EQ(StatusAfterSignal({"simulate", job, "--out", dir + "/out/run.csv"}, SIGINT, 500, 1), 130);
  EXPECT_EQ(FilesIn(dir + "/out"), 0) << "the partial CSV went with the run";
}

TEST(Cli, SigtermInsideALongEvaluationStopsTheTuneAtOnceWithItsResult) {
  const std::string dir = FreshDir("tune_long_sigterm");
  const std::string job = LongRunJob(dir);
  EXPECT_EQ(StatusAfterSignal({"tune", job, "--quiet", "--threads", "2", "--out", dir + "/out"}, SIGTERM, 1000, 1), 143);
  EXPECT_NE(ReadAll(dir + "/out/gains.yaml").find("interrupted: true"), std::string::npos);
  EXPECT_NE(ReadAll(dir + "/out/checkpoint.csv").find("stage,"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/report.md"));
}

TEST(Cli, ASecondTuneIntoTheSameFolderIsRefusedAtOnceNamingTheFirst) {
  const std::string out = testing::TempDir() + "tune_locked";
  const pid_t first = StartPaperTune(out, "1");
  for (int i = 0; i < 100 && !std::filesystem::exists(out + "/checkpoint.csv"); ++i) usleep(50000);
  const Result second = RunTwbmr("tune " + kSource + "/configs/paper.yaml --quiet --out " + out);
  kill(first, SIGINT);
  int status = 0;
  waitpid(first, &status, 0);
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("another twbmr run (process " + std::to_string(first) + ")"), std::string::npos)
      << second.output;
  // The first run's result is its own, and the lock is gone with it.
  EXPECT_NE(ReadAll(out + "/gains.yaml").find("interrupted: true"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + "/.twbmr.lock"));
}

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

// Width and height of a PNG image from its IHDR chunk; 0 x 0 when the file
// is not a PNG.
std::pair<unsigned, unsigned> PngSize(const std::string& path) {
  const std::string bytes = ReadAll(path);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  const auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

// The number in the "twbmr" column of the claims row that starts with `claim`.
double ClaimValue(const std::string& md, const std::string& claim) {
  const auto row = md.find("| " + claim + " |");
  if (row == std::string::npos) return std::nan("");
  const auto paper_end = md.find(" | ", row + claim.size() + 3);
  return std::stod(md.substr(paper_end + 3));
}

TEST(Cli, ReportDrawsEveryPaperFigureAndItsClaimsMatchItsOwnRuns) {
  const std::string out = FreshDir("report_case");
  const Result r = RunTwbmr("report " + kSource + "/configs/paper.yaml --claims " + kSource +
                            "/configs/paper_claims.yaml --figures " + kSource + "/configs/paper_figures.yaml --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string md = ReadAll(out + "/report.md");
  for (const char* fig : {"fig3_balance.png", "fig4_track.png", "fig5_disturbance.png", "fig6_payload.png",
                          "fig7_compare.png", "torques.png"}) {
    EXPECT_NE(md.find(std::string("](") + fig + ")"), std::string::npos) << fig;
    const auto [w, h] = PngSize(out + "/" + fig);  // gnuplot is installed with the project
    EXPECT_GE(w, 400u) << fig;
    EXPECT_GE(h, 300u) << fig;
  }
  // The claims, recomputed here from the report's own balance CSV by docs/model.md §7:
  // settling is the last time outside the band, overshoot max(0, -min alpha).
  std::ifstream csv(out + "/data/balance.csv");
  const CsvTable run = ParseCsvTable(std::string(std::istreambuf_iterator<char>(csv), {}));
  double settle = 0, min_alpha = 0;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const double t = run.Number(k, "t"), alpha = run.Number(k, "alpha"), speed = run.Number(k, "v"), e_x = run.Number(k, "e_x");
    if (std::abs(e_x) > 0.05 || std::abs(speed) > 0.05 || std::abs(alpha) > 0.02) settle = t;
    min_alpha = std::min(min_alpha, alpha);
  }
  EXPECT_NEAR(ClaimValue(md, "balance: x, v, alpha in their bands by"), settle, 5e-4);
  EXPECT_NEAR(ClaimValue(md, "balance: alpha overshoot"), -min_alpha, 5e-4);
}

// Without a figures file each scenario gets a figure of its own, and none
// of the paper's is drawn.
TEST(Cli, ReportWithoutAFiguresFileDrawsEachScenario) {
  const std::string out = FreshDir("report_plain");
  const Result r = RunTwbmr("report " + kSource + "/tests/data/every_key.yaml --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string md = ReadAll(out + "/report.md");
  for (const char* fig : {"scenario_balance.png", "scenario_track.png", "scenario_turn.png"}) {
    EXPECT_NE(md.find(std::string("](") + fig + ")"), std::string::npos) << fig;
    EXPECT_GE(PngSize(out + "/" + fig).first, 400u) << fig;
  }
  EXPECT_EQ(md.find("Fig. 3"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + "/fig3_balance.png"));
}

TEST(Cli, RobustnessIsTheSameForAnyThreadCountAndCountsWhatItsSamplesShow) {
  const std::string a = FreshDir("robust_t1"), b = FreshDir("robust_t2");
  const std::string job = "tests/data/robust_small.yaml";
  // About a third of the samples settle by 5.9 s where 95 % are asked: not met, exit 1.
  const Result r1 = RunTwbmr("robustness " + job + " --quiet --threads 1 --out " + a);
  ASSERT_EQ(r1.status, 1) << r1.output;
  const Result r2 = RunTwbmr("robustness " + job + " --quiet --threads 2 --out " + b);
  ASSERT_EQ(r2.status, 1) << r2.output;
  const std::string samples = ReadAll(a + "/samples.csv");
  EXPECT_EQ(samples, ReadAll(b + "/samples.csv"));
  const auto summary = [](const std::string& out) { return out.substr(out.find("###"), out.find("\nwrote") - out.find("###")); };
  EXPECT_EQ(summary(r1.output), summary(r2.output));
  // Count, from samples.csv, the balance samples that fell and those that
  // settled by 5.9 s, and find the same fraction in the summary.
  const CsvTable table = ParseCsvTable(samples);
  const std::vector<std::string>& header = table.header;
  const auto col = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  int n = 0, met = 0, seeds_ok = 0;
  std::uint64_t first_seed = 0;
  std::vector<double> settles;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    if (table.Cell(k, "scenario") != "balance") continue;
    ++n;
    const bool completed = table.Cell(k, "outcome") == "completed";
    met += completed && table.Number(k, "settle_all") <= 5.9;
    if (completed) settles.push_back(table.Number(k, "settle_all"));
    // Verification's noise: a stream of its own, one seed a sample, none the
    // tuning's (sensors.seed 1 + j for its samples j).
    const std::uint64_t seed = std::stoull(table.Cell(k, "noise_seed"));
    const std::uint64_t sample = std::stoull(table.Cell(k, "sample"));
    if (sample == 0) first_seed = seed;
    seeds_ok += seed - first_seed == sample && (seed < 1 || seed - 1 >= 1000000);
  }
  EXPECT_EQ(n, 40);
  EXPECT_EQ(seeds_ok, 40);
  std::ostringstream fraction;
  fraction << "| settle_all <= 5.9 | " << static_cast<double>(met) / n << " |";
  EXPECT_GT(met, 0);
  EXPECT_LT(met, n);
  EXPECT_NE(r1.output.find(fraction.str()), std::string::npos) << fraction.str() << "\n" << r1.output;
  // summary.csv's settling quantiles of balance: linear between the order
  // statistics of the samples that stayed up, at q (n - 1); between two
  // that never settled, never.
  std::sort(settles.begin(), settles.end());
  const auto quantile = [&](double q) {
    const double at = q * static_cast<double>(settles.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(at);
    if (lo + 1 == settles.size() || settles[lo + 1] == settles[lo]) return settles[lo];
    return settles[lo] + (at - lo) * (settles[lo + 1] - settles[lo]);
  };
  const CsvTable summary_table = ReadCsvTable(a + "/summary.csv");
  std::vector<std::string> quoted;
  for (const std::vector<std::string>& row : summary_table.rows) {
    if (row[0] == "balance") quoted = row;
  }
  const std::string balance = quoted.empty() ? "" : quoted[0];
  ASSERT_GE(quoted.size(), 6u) << balance;
  EXPECT_DOUBLE_EQ(std::stod(quoted[3]), quantile(0.05)) << balance;
  EXPECT_DOUBLE_EQ(std::stod(quoted[4]), quantile(0.5)) << balance;
  EXPECT_DOUBLE_EQ(std::stod(quoted[5]), quantile(0.95)) << balance;
  // A column per drawn parameter: the four identified, I_A, I_C.
  for (const char* p : {"m_p", "J", "I_B", "c", "I_A", "I_C"}) EXPECT_LT(col(p), static_cast<long>(header.size())) << p;
  for (const char* fig : {"envelope_balance.png", "envelope_track.png", "settling_histogram.png", "settling_vs_parameters.png"}) {
    EXPECT_GE(PngSize(a + "/" + fig).first, 400u) << fig;
  }
}

// The exported header compiles under -Wall -Wextra -Werror with `using
// namespace` of it beside the C library's math (whose gamma() clashed with
// a bare constant), whatever the gain file's name holds: a line break and a
// declaration, a comment's end, quotes. The name reaches the header only as
// text: the program compiled with it sees no `injected`.
TEST(Cli, TheExportedHeaderCompilesWithUsingNamespaceWhateverTheFileIsNamed) {
  const std::string dir = FreshDir("export_compile");
  std::filesystem::create_directories(dir);
  // The third is the file `int injected = 42; \` in the folder `a*`: its path ends a block comment.
  const std::string names[] = {"gains.yaml", "g\nint injected = 42;\n#define X", "a*/int injected = 42; \\",
                               "g\"; int injected = 42; \"\\"};
  std::filesystem::create_directories(dir + "/a*");
  int i = 0;
  for (const std::string& name : names) {
    const std::string gains = dir + "/" + name;
    std::filesystem::copy_file(kSource + "/tests/data/export/gains.yaml", gains);
    const std::string header = dir + "/h" + std::to_string(i) + ".h";
    ASSERT_EQ(RunProgram({kExe, "export", gains, "--job", kSource + "/tests/data/export/job.yaml", "--format", "cpp",
                          "--node", "balancer", "--out", header},
                         kSource, "", "")
                  .status,
              0)
        << name;
    const std::string program = dir + "/main" + std::to_string(i) + ".cc";
    std::ofstream(program) << "#include <cmath>\n#include \"" << header << "\"\nusing namespace balancer;\n"
                           << "#ifdef X\n#error X was defined\n#endif\n"
                           << "int main() { return (Gains::gamma > 0 && std::tgamma(2.0) == 1.0 && kProvenance[0] != 0 &&\n"
                           << "                     Controller::has_torque_limit && Plant::m_p > 0) ? 0 : 1; }\n"
                           << "int injected_probe() { return sizeof(&injected); }\n";
    // The last line must not compile: `injected` is declared nowhere.
    const Result compile = RunProgram({TWBMR_CXX, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", program},
                                      dir, "", "");
    EXPECT_NE(compile.status, 0) << name << ": `injected` is declared";
    EXPECT_NE(compile.output.find("injected"), std::string::npos) << name << ": " << compile.output;
    EXPECT_EQ(compile.output.find("error: #error"), std::string::npos) << name;
    // Without the probe, it compiles clean.
    std::string text = ReadAll(program);
    text = text.substr(0, text.find("int injected_probe"));
    std::ofstream(program) << text;
    const Result clean = RunProgram({TWBMR_CXX, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", program},
                                    dir, "", "");
    EXPECT_EQ(clean.status, 0) << name << ": " << clean.output;
    ++i;
  }
}

TEST(Cli, AGainFileCarriesTheControllerOptionsItWasTunedWith) {
  // The same gains with controller: {boundary_layer: 0.1} in the gain file
  // simulate as a job with that boundary layer does, not as the job's sgn().
  const std::string dir = FreshDir("gain_controller");
  std::filesystem::create_directories(dir);
  const std::string gains = "{kx: 0.72, kbeta: 3.3, c1: 0.0125, c2: 0.012, c3: 3.4, c4: 0.0157, c5: 2.07, k1: 11.8, "
                            "k2: 1.04, k3: 1.28, k4: 14.6, gamma: 0.138, zeta: 0.14}";
  const std::string scenarios = "scenarios:\n  - {name: balance, duration: 3, initial: {alpha: 0.5}}\n";
  std::ofstream(dir + "/sgn.yaml") << "gains: " << gains << "\n" << scenarios;
  std::ofstream(dir + "/layer.yaml") << "controller: {boundary_layer: 0.1}\ngains: " << gains << "\n" << scenarios;
  std::ofstream(dir + "/set.yaml") << "gains: " << gains << "\ncontroller: {boundary_layer: 0.1, eps: 0.001}\n";
  ASSERT_EQ(RunTwbmr("simulate " + dir + "/sgn.yaml --out " + dir + "/sgn.csv").status, 0);
  ASSERT_EQ(RunTwbmr("simulate " + dir + "/layer.yaml --out " + dir + "/layer.csv").status, 0);
  ASSERT_EQ(RunTwbmr("simulate " + dir + "/sgn.yaml --gains " + dir + "/set.yaml --out " + dir + "/with_set.csv").status, 0);
  EXPECT_EQ(ReadAll(dir + "/with_set.csv"), ReadAll(dir + "/layer.csv"));
  EXPECT_NE(ReadAll(dir + "/with_set.csv"), ReadAll(dir + "/sgn.csv"));
}

TEST(Cli, PolesFromASmallTiltReachesTheLinearLimitThatOneRadianMisses) {
  // A coarse grid (poles 1 to 7 /s): from 0.01 rad, bands scaled, the linear
  // design settles well inside 3 s; from 1 rad no design of the grid does
  // with the same relative overshoot, and the small-tilt optimum falls.
  const std::string out = FreshDir("poles_tilts");
  const Result r = RunTwbmr("poles " + kSource + "/configs/paper.yaml --tilts 1,0.01 --step 1 --max-rate 7 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out + "/tilt.csv");
  std::string header, small, large;
  std::getline(in, header);
  std::getline(in, small);
  std::getline(in, large);
  ASSERT_EQ(header.rfind("tilt,fastest_settle,fastest_overshoot_ratio,", 0), 0u) << header;
  double tilt = 0, settle = 0, ratio = 0;
  ASSERT_EQ(std::sscanf(small.c_str(), "%lf,%lf,%lf", &tilt, &settle, &ratio), 3) << small;
  EXPECT_EQ(tilt, 0.01);  // sorted: the smallest tilt first
  EXPECT_LT(settle, 2.5);
  EXPECT_LE(ratio, 0.4);
  ASSERT_EQ(std::sscanf(large.c_str(), "%lf,%lf", &tilt, &settle), 2) << large;
  EXPECT_EQ(tilt, 1.0);
  EXPECT_TRUE(std::isnan(settle) || settle > 4.0) << large;  // nan: no design of the grid within the bound
  EXPECT_NE(r.output.find("tilt 1 rad: poles"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("small-tilt optimum: falls"), std::string::npos) << r.output;
}

// The rows of DIR/sweep.csv: value, stays_up, settle_all, overshoot_alpha, peak_torque, front_settle_all.
std::vector<std::array<double, 6>> SweepRows(const std::string& dir) {
  std::ifstream in(dir + "/sweep.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind(",cost,stays_up,settle_all,overshoot_alpha,peak_torque,front_settle_all,gains"),
            line.find(",cost,"))
      << line;
  std::vector<std::array<double, 6>> rows;
  while (std::getline(in, line)) {
    std::array<double, 6> r{};
    double cost = 0;
    EXPECT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &r[0], &cost, &r[1], &r[2], &r[3], &r[4], &r[5]), 7)
        << line;
    rows.push_back(r);
  }
  return rows;
}

TEST(Cli, OvershootSweepHonoursEachBoundAndItsFrontNeverRises) {
  const std::string out = FreshDir("sweep_front");
  const Result r = RunTwbmr("sweep " + kSource + "/tests/data/tune_small.yaml --stage balancing --requirement overshoot_alpha "
                            "--values 0.9,0.6,0.75 --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = SweepRows(out);
  ASSERT_EQ(rows.size(), 3u);
  const int by_bound[] = {1, 2, 0};  // 0.6, 0.75, 0.9: the rows keep the command's order
  for (int k = 0; k < 3; ++k) {
    const auto& [bound, up, settle, overshoot, peak, front] = rows[by_bound[k]];
    ASSERT_EQ(up, 1) << "bound " << bound;
    EXPECT_LE(overshoot, bound + 1e-3) << "the bound is hard";
    EXPECT_LE(front, settle) << "the front is at least as good as the bound's own run";
    double fastest_within = std::numeric_limits<double>::infinity();
    for (const auto& q : rows) {
      if (q[3] <= bound) fastest_within = std::min(fastest_within, q[2]);
    }
    EXPECT_EQ(front, fastest_within) << "bound " << bound << ": only sets that meet it count";
    if (k > 0) {
      EXPECT_LE(front, rows[by_bound[k - 1]][5]) << "a looser bound keeps every set a tighter one allows";
    }
  }
}

TEST(Cli, TorqueLimitSweepClampsEveryWheel) {
  const std::string out = FreshDir("sweep_torque");
  const Result r = RunTwbmr("sweep " + kSource + "/tests/data/tune_small.yaml --stage balancing --torque-limits 40,400 "
                            "--settle 3.5 --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = SweepRows(out);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) EXPECT_LE(row[4], row[0] + 1e-9) << "peak torque above the limit " << row[0];
  EXPECT_NE(r.output.find("torque limit"), std::string::npos) << r.output;
}

}  // namespace
