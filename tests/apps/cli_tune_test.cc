// The twbmr executable as a user runs it: tune, its checkpoints and the signals that stop a run.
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

// `twbmr template` written as DIR/job.yaml, in a fresh folder named name.
std::string TemplateJobIn(const std::string& name) {
  const std::string dir = FreshDir(name);
  std::filesystem::create_directories(dir);
  const Result t = RunTwbmr("template");
  EXPECT_EQ(t.status, 0) << t.output;
  std::ofstream(dir + "/job.yaml") << t.output;
  return dir;
}

// The template is a job: it simulates, and its stage tunes.
TEST(Cli, TheTemplateIsAJobThatSimulatesAndTunes) {
  const std::string dir = TemplateJobIn("template_job");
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
  const std::string dir = TemplateJobIn("template_tuned");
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


// tune_small.yaml with a requirement of its last stage: 1 m from 1 rad in
// 4 s is far past what any balancing set settles in, 5 s is not.
std::string RequiringJob(const std::string& dir, const std::string& requirement) {
  std::filesystem::create_directories(dir);
  std::string job = ReadAll(kSource + "/tests/data/tune_small.yaml");
  const std::string terms = "        terms: {settle_alpha: 1, itae_alpha: 1, overshoot_alpha: 1}\n";
  job.replace(job.find(terms), terms.size(), terms + "        requirements:\n          " + requirement + "\n");
  std::ofstream(dir + "/job.yaml") << job;
  return dir + "/job.yaml";
}

// A set that misses a requirement of the last stage on the nominal plant is
// tuned, but not good enough: exit 4, said aloud; a goal it misses is said
// but leaves the exit status 0, and so does a requirement it meets.
TEST(Cli, TuneExitsFourWhenTheSetMissesARequirementAndZeroForAGoal) {
  const std::string root = FreshDir("tune_requirements");
  const Result missed = RunTwbmr("tune " + RequiringJob(root + "/missed", "overshoot_alpha: {max: 0.001}") +
                                 " --quiet --no-report --threads 2 --out " + root + "/missed/out");
  EXPECT_EQ(missed.status, 4) << missed.output;
  EXPECT_NE(missed.output.find("misses 'overshoot_alpha <= 0.001' in scenario 'balance'"), std::string::npos) << missed.output;
  EXPECT_NE(missed.output.find("(exit 4): tuned, but not good enough"), std::string::npos) << missed.output;
  // The set and its files are written all the same.
  EXPECT_NE(ReadAll(root + "/missed/out/gains.yaml").find("interrupted: false"), std::string::npos);
  const Result goal = RunTwbmr("tune " + RequiringJob(root + "/goal", "overshoot_alpha: {max: 0.001, goal: true}") +
                               " --quiet --no-report --threads 2 --out " + root + "/goal/out");
  EXPECT_EQ(goal.status, 0) << goal.output;
  EXPECT_NE(goal.output.find("misses the goal 'overshoot_alpha <= 0.001'"), std::string::npos) << goal.output;
  const Result met = RunTwbmr("tune " + RequiringJob(root + "/met", "overshoot_alpha: {max: 1.0}") +
                              " --quiet --no-report --threads 2 --out " + root + "/met/out");
  EXPECT_EQ(met.status, 0) << met.output;
}

// A set tuned with --identified records the robot it was tuned for, and
// simulate, export and report run it on that robot again without being
// told; another identification is said aloud.
TEST(Cli, ASetTunedForAnIdentifiedRobotCarriesItToSimulateAndExport) {
  const std::string root = FreshDir("tuned_for");
  std::filesystem::create_directories(root);
  // An identification of a robot 4 samples late, with a 4 ms lag and a pitch bias of 0.003 rad.
  std::ofstream(root + "/robot.yaml") << ReadAll(kSource + "/tests/data/robots/middle_late.yaml");
  const std::string job = kSource + "/tests/data/tune_small.yaml";
  const Result tune = RunTwbmr("tune " + job + " --identified " + root + "/robot.yaml --quiet --no-report --out " + root + "/out");
  ASSERT_EQ(tune.status, 0) << tune.output;
  const YAML::Node set = YAML::LoadFile(root + "/out/gains.yaml");
  ASSERT_TRUE(set["tuned_for"]) << ReadAll(root + "/out/gains.yaml");
  EXPECT_EQ(set["tuned_for"]["identified"].as<std::string>(), root + "/robot.yaml");
  EXPECT_EQ(set["tuned_for"]["sensors"]["delay"].as<int>(), 4);
  EXPECT_DOUBLE_EQ(set["tuned_for"]["sensors"]["bias"]["alpha"].as<double>(), 0.003);
  EXPECT_DOUBLE_EQ(set["tuned_for"]["actuator"]["time_constant"].as<double>(), 0.004);
  // The exported header is the robot's, with no --job or --identified given.
  const Result c = RunTwbmr("export " + root + "/out/gains.yaml --format c --node robot --out " + root + "/c");
  ASSERT_EQ(c.status, 0) << c.output;
  const std::string header = ReadAll(root + "/c/robot.h");
  EXPECT_NE(header.find("#define robot_TUNED_DELAY 4 "), std::string::npos) << header;
  EXPECT_NE(header.find("#define robot_TUNED_LAG 0.004 "), std::string::npos) << header;
  EXPECT_NE(header.find("#define robot_TUNED_BIAS_ALPHA 0.003 "), std::string::npos) << header;
  // simulate sees the measurement 4 samples late, as the robot does: the
  // same run as with --identified given.
  const Result a = RunTwbmr("simulate " + job + " --gains " + root + "/out/gains.yaml --out " + root + "/a.csv");
  const Result b = RunTwbmr("simulate " + job + " --gains " + root + "/out/gains.yaml --identified " + root +
                            "/robot.yaml --out " + root + "/b.csv");
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(ReadAll(root + "/a.csv"), ReadAll(root + "/b.csv"));
  const Result plain = RunTwbmr("simulate " + job + " --out " + root + "/plain.csv");
  EXPECT_NE(ReadAll(root + "/a.csv"), ReadAll(root + "/plain.csv"));
  // Another robot than the one it was tuned for is said aloud.
  std::ofstream(root + "/other.yaml") << ReadAll(kSource + "/tests/data/robots/light_tall.yaml");
  const Result other = RunTwbmr("export " + root + "/out/gains.yaml --format c --node robot --identified " + root +
                                "/other.yaml --out " + root + "/c_other");
  EXPECT_EQ(other.status, 0) << other.output;
  EXPECT_NE(other.output.find("was tuned for the robot of " + root + "/robot.yaml"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("this run uses " + root + "/other.yaml instead"), std::string::npos) << other.output;
}

}  // namespace
