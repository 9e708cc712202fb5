#include "io/job_reader.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>

#include <filesystem>

#include <map>

#include <set>

#include <gtest/gtest.h>

#include "io/claims_file.h"
#include "tests/temp_file.h"

namespace twbmr {
namespace {

const char* kGood = R"(plant: {m_p: 27}
controller: {Ts: 0.001}
gains: {kx: 1, kbeta: 1, c1: 0.5, c2: 0.1, c3: 5, c4: 2, c5: 2, k1: 1, k2: 5, k3: 1, k4: 5, gamma: 0.2, zeta: 0.5}
scenarios:
  - name: balance
    duration: 2
    initial: {alpha: 1.0}
    reference: {type: hold}
)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The error's text for a job, or "" when it loads.
std::string LoadError(const std::string& text) {
  const std::string path = WriteTemp(text);
  try {
    LoadJob(path);
  } catch (const InputError& e) {
    std::string msg = e.what();
    std::remove(path.c_str());
    return Replace(msg, path, "JOB");
  }
  std::remove(path.c_str());
  return "";
}

TEST(JobReader, ReadsAGoodJobWithDefaults) {
  const std::string path = WriteTemp(kGood);
  const Job job = LoadJob(path);
  EXPECT_DOUBLE_EQ(job.plant.m_p, 27);
  EXPECT_DOUBLE_EQ(job.plant.c, 0.7);  // default
  EXPECT_EQ(job.controller.q1, 5);
  ASSERT_TRUE(job.gains);
  EXPECT_DOUBLE_EQ(job.gains->zeta, 0.5);
  ASSERT_EQ(job.scenarios.size(), 1u);
  EXPECT_DOUBLE_EQ(job.scenarios[0].initial[kAlpha], 1.0);
  EXPECT_DOUBLE_EQ(job.scenarios[0].duration, 2);
  std::remove(path.c_str());
}

TEST(JobReader, ScenarioOverridesStackOnTheJob) {
  std::string text = std::string(kGood) + "    plant: {m_p: 33}\n    controller: {type: hsmc}\n";
  const std::string path = WriteTemp(text);
  const Job job = LoadJob(path);
  EXPECT_DOUBLE_EQ(job.scenarios[0].plant.m_p, 33);
  EXPECT_DOUBLE_EQ(job.plant.m_p, 27);  // the nominal model stays
  EXPECT_EQ(job.scenarios[0].controller.type, ControllerType::kHsmc);
  EXPECT_DOUBLE_EQ(job.scenarios[0].controller.Ts, 0.001);
  std::remove(path.c_str());
}

struct BadCase {
  const char* what;
  std::string text;
  const char* expected;  // regex on the message, JOB standing for the path
};

class BadJob : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadJob, NamesFileLineAndKey) {
  const std::string msg = LoadError(GetParam().text);
  EXPECT_TRUE(std::regex_search(msg, std::regex(GetParam().expected))) << GetParam().what << ": " << msg;
}

std::string CaseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.what;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadJob,
    ::testing::Values(
        BadCase{"unknown key", Replace(kGood, "m_p: 27", "m_p: 27, mass: 3"), "^JOB:1:18: plant.mass: unknown key \\(the keys here: D, L, R, m_p, m_w, J, K, I_A, I_B, I_C, g, c\\)$"},
        BadCase{"misspelt key", Replace(kGood, "m_p: 27", "m_p: 27, m_pp: 3"), "^JOB:1:18: plant.m_pp: unknown key; did you mean 'm_p'\\? \\(the keys"},
        BadCase{"negative mass", Replace(kGood, "m_p: 27", "m_p: -27"), "^JOB:1:14: plant.m_p: must be > 0, got -27$"},
        BadCase{"even q", Replace(kGood, "Ts: 0.001", "q1: 4"), "^JOB:2:18: controller.q1: must be a positive odd"},
        BadCase{"q >= p", Replace(kGood, "Ts: 0.001", "q2: 9"), "^JOB:2:18: controller.q2: needs q2 < p2"},
        BadCase{"Ts <= 0", Replace(kGood, "Ts: 0.001", "Ts: 0"), "^JOB:2:18: controller.Ts: must be > 0, got 0$"},
        BadCase{"missing gain", Replace(kGood, "kx: 1, ", ""), "^JOB:3:8: gains.kx: missing required key$"},
        BadCase{"wrong type", Replace(kGood, "duration: 2", "duration: soon"),
                "^JOB:6:15: scenarios\\[0\\].duration: expected a number, got 'soon'$"},
        BadCase{"no scenarios", Replace(kGood, "scenarios:", "other:"), "scenarios: missing required key"},
        BadCase{"unknown reference", Replace(kGood, "type: hold", "type: spiral"),
                "^JOB:8:23: scenarios\\[0\\].reference.type: expected hold, line or circle"},
        BadCase{"duplicate key", Replace(kGood, "m_p: 27", "m_p: 27, m_p: 28"), "^JOB:1:18: plant.m_p: duplicate key$"},
        BadCase{"syntax", Replace(kGood, "plant: {m_p: 27}", "plant: {m_p: 27"), "^JOB:2:.*YAML syntax error"},
        BadCase{"fork spread above 1",
                std::string(kGood) + "tuning:\n  stages:\n    - name: s\n      free: {k2: {lower: 1, upper: 9}}\n"
                                     "      cost: {scenarios: [balance], terms: {settle_all: 1}}\n"
                                     "      optimizers: [{algorithm: LN_SBPLX, max_evals: 10}]\n"
                                     "      fork_spread: 1.5\n",
                "^JOB:15:20: tuning.stages\\[0\\].fork_spread: must be in \\[0, 1\\], got 1.5$"}),
    CaseName);

TEST(JobReader, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadJob("/nonexistent/job.yaml"), InputError);
}

TEST(GainsFile, NeedsAllThirteenGains) {
  const std::string path = WriteTemp("cost: 3\ngains: {kx: 1}\n");
  try {
    LoadGainsFile(path);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    // All twelve at once, not one error at a time.
    EXPECT_NE(std::string(e.what()).find(":2:8: gains: missing 12 of the 13 gains: kbeta, c1, c2, c3, c4, c5, k1, k2, k3, k4, gamma, zeta"),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace twbmr

namespace twbmr {
namespace {

const std::string kTree = TWBMR_SOURCE_DIR;

bool AnyWarningHas(const Job& job, const std::string& text) {
  for (const std::string& w : job.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

// --identified with a result that found the robot's latency, pitch bias
// and lag: every scenario takes them, and each key where the job guessed
// otherwise gets a warning naming it.
TEST(IdentifiedRobot, ReplacesTheJobsGuessesWithAWarningPerKey) {
  const std::string result = kTree + "/configs/robot_log_identified.yaml";
  const Job guessed = LoadJob(kTree + "/configs/robot.yaml");
  const Job job = LoadJob(kTree + "/configs/robot.yaml", "", result);
  const YAML::Node file = YAML::LoadFile(result);
  const int delay = file["sensors"]["delay"].as<int>();
  const double bias = file["sensors"]["bias"]["alpha"].as<double>();
  const double tau = file["actuator"]["time_constant"].as<double>();
  ASSERT_NE(delay, guessed.scenarios[0].sensors.delay);
  for (const Scenario& sc : job.scenarios) {
    EXPECT_EQ(sc.sensors.delay, delay) << sc.name;
    EXPECT_EQ(sc.sensors.bias[kAlpha], bias) << sc.name;
    EXPECT_EQ(sc.actuator.time_constant, tau) << sc.name;
  }
  EXPECT_TRUE(AnyWarningHas(job, "sensors.delay: the job says 2")) << job.warnings.size();
  EXPECT_TRUE(AnyWarningHas(job, "sensors.bias.alpha"));
  EXPECT_TRUE(AnyWarningHas(job, "actuator.time_constant: the job says 0.005"));
  EXPECT_TRUE(guessed.warnings.empty());
}

// A robot file may carry its motors' torque limit per wheel, which a log
// cannot tell: every scenario's controller clamps there, and the job's
// own limit (50 N m) is reported as replaced. A limit that is not positive
// is an input error naming the key.
TEST(IdentifiedRobot, TakesTheTorqueLimitItsFileStates) {
  const std::string heavy = kTree + "/tests/data/robots/heavy.yaml";
  const double limit = YAML::LoadFile(heavy)["actuator"]["torque_limit"].as<double>();
  const Job guessed = LoadJob(kTree + "/configs/robot.yaml");
  ASSERT_NE(guessed.controller.torque_limit.value(), limit);
  const Job job = LoadJob(kTree + "/configs/robot.yaml", "", heavy);
  EXPECT_EQ(job.controller.torque_limit.value(), limit);
  for (const Scenario& sc : job.scenarios) EXPECT_EQ(sc.controller.torque_limit.value(), limit) << sc.name;
  EXPECT_TRUE(AnyWarningHas(job, "controller.torque_limit: the job says 50"));
  std::ifstream in(heavy);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    LoadJob(kTree + "/configs/robot.yaml", "", WriteTemp(Replace(text, "torque_limit: 90", "torque_limit: -5")));
    FAIL() << "a negative torque limit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("torque_limit"), std::string::npos) << e.what();
  }
}

// The uncertainty draws the bias and the lag with the plant, from the
// result's covariance widened by the job's scale (3): over many draws their
// means and spreads are the file's.
TEST(IdentifiedRobot, DrawsTheBiasAndTheLagFromTheResultsCovariance) {
  const std::string result = kTree + "/configs/robot_log_identified.yaml";
  Job job = LoadJob(kTree + "/configs/robot.yaml", "", result);
  job.uncertainty->drift = Drift{};  // the job's allowance beside the log: tested below
  const YAML::Node file = YAML::LoadFile(result);
  const double scale = 3;
  const int n = 4000;
  for (const char* name : {"sensors.bias.alpha", "actuator.time_constant"}) {
    const double value = file["parameters"][name]["value"].as<double>();
    const double sd = file["parameters"][name]["std"].as<double>();
    double sum = 0, sum2 = 0;
    for (int j = 0; j < n; ++j) {
      const Scenario s =
          SampleScenario(job.scenarios[0], DrawParameters(*job.uncertainty, job.plant, j, Stream::kTuning), j, Stream::kTuning);
      const double x = std::string(name) == "actuator.time_constant" ? s.actuator.time_constant : s.sensors.bias[kAlpha];
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, spread = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, value, 4 * scale * sd / std::sqrt(n)) << name;
    EXPECT_NEAR(spread, scale * sd, 0.1 * scale * sd) << name;
  }
}

// The robot job's drift: around each scenario's own bias (none), a
// uniform offset of +-0.012 rad; the delay 2 samples one either way; the lag
// times a positive normal factor of std 0.3. Over many draws each has the
// moments of its distribution (uniform on [-a, a]: variance a^2 / 3).
TEST(IdentifiedRobot, TheJobsDriftMovesTheBiasTheDelayAndTheLagOfEverySample) {
  const Job job = LoadJob(kTree + "/configs/robot.yaml", "", kTree + "/configs/robot_identified.yaml");
  const int n = 6000;
  for (const Scenario& sc : job.scenarios) {
    double sum = 0, sum2 = 0, lag_sum = 0, lag_sum2 = 0;
    std::map<int, int> delays;
    for (int j = 0; j < n; ++j) {
      const Scenario s = SampleScenario(sc, DrawParameters(*job.uncertainty, job.plant, j, Stream::kTuning), j, Stream::kTuning);
      const double offset = s.sensors.bias[kAlpha] - sc.sensors.bias[kAlpha];
      ASSERT_LE(std::abs(offset), 0.012 + 1e-3) << sc.name << ": beyond the drift and the identified spread";
      sum += offset;
      sum2 += offset * offset;
      ++delays[s.sensors.delay];
      const double factor = s.actuator.time_constant / sc.actuator.time_constant;
      ASSERT_GT(factor, 0) << sc.name;
      lag_sum += factor;
      lag_sum2 += factor * factor;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, 0, 4 * 0.012 / std::sqrt(3.0 * n)) << sc.name;
    EXPECT_NEAR(var, 0.012 * 0.012 / 3, 0.1 * 0.012 * 0.012 / 3) << sc.name;
    const double lag_mean = lag_sum / n, lag_sd = std::sqrt(lag_sum2 / n - lag_mean * lag_mean);
    EXPECT_NEAR(lag_mean, 1, 4 * 0.3 / std::sqrt(n)) << sc.name;
    EXPECT_NEAR(lag_sd, 0.3, 0.03) << sc.name;
    ASSERT_EQ(delays.size(), 3u) << sc.name;
    const double p[] = {0.25, 0.5, 0.25};
    int k = 0;
    for (const auto& [delay, count] : delays) {
      EXPECT_EQ(delay, sc.sensors.delay - 1 + k) << sc.name;
      EXPECT_NEAR(count / static_cast<double>(n), p[k], 4 * std::sqrt(p[k] * (1 - p[k]) / n)) << sc.name << ", delay " << delay;
      ++k;
    }
  }
}

// Verification never replays what the tuning saw: no plant or noise seed of
// a robustness run (its default seed, a thousand samples of every scenario)
// is one that any tuning stage of the robot job drew.
TEST(IdentifiedRobot, VerificationSharesNoPlantOrNoiseSeedWithTuning) {
  const Job job = LoadJob(kTree + "/configs/robot.yaml", "", kTree + "/configs/robot_identified.yaml");
  std::set<std::uint64_t> tuning_plants, tuning_noise;
  for (const StageSpec& stage : job.tuning->stages) {
    for (const std::string& name : stage.cost.scenarios) {
      for (int j = 0; j < std::max(1, stage.cost.samples); ++j) {
        tuning_plants.insert(PlantSeed(job.uncertainty->seed, Stream::kTuning, j));
        tuning_noise.insert(SampleScenario(*job.FindScenario(name), PlantDraw{}, j, Stream::kTuning).sensors.seed);
      }
    }
  }
  ASSERT_FALSE(tuning_noise.empty());
  int checked = 0;
  for (const Scenario& sc : job.scenarios) {
    for (int j = 0; j < 1000; ++j, ++checked) {
      EXPECT_EQ(tuning_plants.count(PlantSeed(job.uncertainty->seed, Stream::kVerification, j)), 0u) << j;
      EXPECT_EQ(tuning_noise.count(SampleScenario(sc, PlantDraw{}, j, Stream::kVerification).sensors.seed), 0u)
          << sc.name << " sample " << j;
    }
  }
  EXPECT_EQ(checked, 3000);
}

TEST(IdentifiedRobot, AJobDistributionOverAnIdentifiedParameterIsAWarning) {
  const std::string job = WriteTemp(std::string(kGood) + "uncertainty:\n  samples: 4\n  identified: {file: " + kTree +
                                    "/configs/robot_log_identified.yaml}\n  parameters:\n    m_p: {relative: {std: 0.1}}\n");
  const Job loaded = LoadJob(job);
  std::remove(job.c_str());
  EXPECT_TRUE(AnyWarningHas(loaded, "uncertainty.parameters.m_p: overrides the m_p that")) << loaded.warnings.size();
}

}  // namespace
}  // namespace twbmr

namespace twbmr {
namespace {

// A lag's derivatives vanish at 0: a free lag without a start, or started
// at 0, starts at a tenth of its upper bound.
TEST(IdentifyReader, AFreeLagStartedAtZeroStartsAtATenthOfItsUpperBound) {
  for (const char* free : {"{lower: 0, upper: 0.05}", "{initial: 0, lower: 0, upper: 0.05}"}) {
    const std::string path = WriteTemp(std::string(kGood) + "identify:\n  log: log.csv\n  free:\n    actuator.time_constant: " +
                                       free + "\n");
    const Job job = LoadJob(path);
    std::remove(path.c_str());
    ASSERT_EQ(job.identify->free.size(), 1u);
    EXPECT_EQ(job.identify->free[0].param, kActuatorTau);
    EXPECT_DOUBLE_EQ(job.identify->free[0].initial, 0.005) << free;
  }
}

// A claims file's mistakes name the line and key; the shipped one reads.
TEST(ClaimsFile, TheShippedClaimsReadAndMistakesNameTheLineAndKey) {
  const ClaimsFile paper = ReadClaimsFile(std::string(TWBMR_SOURCE_DIR) + "/configs/paper_claims.yaml");
  ASSERT_EQ(paper.claims.size(), 8u);
  EXPECT_EQ(paper.claims[0].metrics, (std::vector<std::string>{"settle_e_x", "settle_v", "settle_alpha"}));
  // FTSMC against HSMC from the comparison study, its path from the claims file's folder.
  EXPECT_EQ(paper.claims[6].kind, Claim::Kind::kStudy);
  EXPECT_EQ(paper.claims[6].digits, 4);
  EXPECT_EQ(paper.claims[6].study_metric, "compare.overshoot_alpha");
  EXPECT_EQ(paper.claims[6].controller, "ftsmc");
  EXPECT_EQ(paper.claims[6].versus, "hsmc");
  EXPECT_EQ(std::filesystem::path(paper.claims[6].study),
            (std::filesystem::path(TWBMR_SOURCE_DIR) / "reports/paper/compare/compare.yaml").lexically_normal());
  ASSERT_TRUE(paper.limit.has_value());
  const auto error = [](const std::string& text) {
    const std::string path = WriteTemp(text);
    try {
      ReadClaimsFile(path);
    } catch (const InputError& e) {
      std::remove(path.c_str());
      return Replace(e.what(), path, "FILE");
    }
    std::remove(path.c_str());
    return std::string();
  };
  EXPECT_EQ(error("claims:\n  - {claim: a, paper: b, scenario: balance, latest_of: [settle_al], at_most: 3}\n"),
            "FILE:2:56: claims[0].latest_of: unknown metric 'settle_al'");
  EXPECT_NE(error("claims:\n  - {claim: a, paper: b, scenario: balance, settles: true, below: x}\n").find("exactly one of"),
            std::string::npos);
  EXPECT_NE(error("claims:\n  - {claim: a, paper: b, scenario: s, settles: true, colour: red}\n").find("colour"),
            std::string::npos);
  EXPECT_NE(error("claims:\n  - {claim: a, paper: b, study: c.yaml, metric: cost, controller: ftsmc}\n").find("claims[0].versus"),
            std::string::npos);
}

}  // namespace
}  // namespace twbmr
