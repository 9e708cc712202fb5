// Identification recovers known parameters from seeded noisy synthetic logs
// (both methods), says when a free set is not identifiable, resists outliers
// with a robust loss, and the smoothing differentiator is exact where it must be.
#include "identify/identifier.h"

#include <cmath>

#include <gtest/gtest.h>

#include "io/job_reader.h"
#include "io/log_csv.h"
#include "objectives/savitzky_golay.h"
#include "identify/synthetic_log.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

// The shipped example: the true plant is the `excited` scenario's.
struct Example {
  Job job = LoadJob(kSource + "/configs/identify.yaml");
  const Scenario& scenario() const { return *job.FindScenario("excited"); }
  LogData Log(unsigned long seed, double outlier_fraction = 0, double outlier_size = 20) const {
    LogSpec spec = *job.log;
    spec.seed = seed;
    spec.outlier_fraction = outlier_fraction;
    spec.outlier_size = outlier_size;
    return MakeSyntheticLog(job.plant, *job.gains, scenario(), spec);
  }
  IdentifySpec Spec(IdentifyMethod method) const {
    IdentifySpec s = *job.identify;
    s.method = method;
    return s;
  }
  double True(int param) const {
    PlantParams p = scenario().plant;
    return PlantParamAt(p, param);
  }
};

const ParameterEstimate& Estimate(const IdentifyResult& r, const std::string& name) {
  for (const ParameterEstimate& e : r.estimates) {
    if (name == EstimateName(e.param)) return e;
  }
  throw std::runtime_error("no estimate of " + name);
}

// The accuracy asked of identification: m_p within 1 %, c within 5 %, J within 5 %.
void ExpectAccurate(const Example& ex, const IdentifyResult& r) {
  const std::pair<const char*, double> tolerance[] = {{"m_p", 0.01}, {"c", 0.05}, {"J", 0.05}};
  for (const auto& [name, tol] : tolerance) {
    const ParameterEstimate& e = Estimate(r, name);
    const double truth = ex.True(e.param);
    EXPECT_NEAR(e.value, truth, tol * truth) << name;
  }
}

// (estimate - truth) / std of every free parameter.
std::vector<double> ZScores(const Example& ex, const IdentifyResult& r) {
  std::vector<double> z;
  for (const ParameterEstimate& e : r.estimates) z.push_back((e.value - ex.True(e.param)) / e.std_dev);
  return z;
}

// Over several seeds the reported std must describe the actual spread: about
// 95 % of the true values inside +-2 sigma, and z-scores of unit spread.
void ExpectCalibrated(const std::vector<double>& z) {
  int inside = 0;
  double sum2 = 0;
  for (double v : z) {
    inside += std::abs(v) <= 2;
    sum2 += v * v;
  }
  const double rms = std::sqrt(sum2 / z.size());
  EXPECT_GE(inside, static_cast<int>(0.85 * z.size())) << inside << " of " << z.size();
  EXPECT_GT(rms, 0.5);  // a std much too large would claim too little
  EXPECT_LT(rms, 1.5);  // a std much too small would claim precision that is not there
}

TEST(SavitzkyGolay, DifferentiatesACubicExactly) {
  const SavitzkyGolay sg(21, 3);
  const double Ts = 0.01;
  std::vector<double> x(50);
  for (int k = 0; k < 50; ++k) {
    const double t = k * Ts;
    x[k] = 1 + 2 * t - 3 * t * t + 4 * t * t * t;
  }
  const double t = 25 * Ts;
  EXPECT_NEAR(sg.Smooth(x, 25), x[25], 1e-12);
  EXPECT_NEAR(sg.Derivative(x, 25, Ts), 2 - 6 * t + 12 * t * t, 1e-9);
  double sum = 0;
  for (double w : sg.interval()) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);  // the held input seen by the derivative is an average
}

TEST(SavitzkyGolay, HeldAverageMatchesTheDerivativeOfAnIntegratedInput) {
  // x[k+1] = x[k] + Ts u[k]: the derivative estimate equals the weighted held input.
  const SavitzkyGolay sg(31, 3);
  const double Ts = 0.001;
  std::vector<double> u(100), x(101, 0.0);
  for (int k = 0; k < 100; ++k) {
    u[k] = std::sin(0.3 * k) + (k % 7 == 0 ? 2.0 : 0.0);
    x[k + 1] = x[k] + Ts * u[k];
  }
  EXPECT_NEAR(sg.Derivative(x, 50, Ts), sg.HeldAverage(u, 50), 1e-9);
}

// Identifies the logs of seeds [first, last) and checks each result's
// accuracy and their joint calibration; returns the results.
std::vector<IdentifyResult> RecoverOverSeeds(const Example& ex, IdentifyMethod method, unsigned long first,
                                             unsigned long last) {
  std::vector<IdentifyResult> results;
  std::vector<double> z;
  for (unsigned long seed = first; seed < last; ++seed) {
    results.push_back(Identify(ex.job.plant, ex.Spec(method), ex.Log(seed)));
    ExpectAccurate(ex, results.back());
    for (double v : ZScores(ex, results.back())) z.push_back(v);
  }
  ExpectCalibrated(z);
  return results;
}

TEST(Identify, EquationErrorRecoversKnownParametersFromNoisyLogs) {
  RecoverOverSeeds(Example(), IdentifyMethod::kEquationError, 20, 28);
}

TEST(Identify, MultipleShootingRecoversKnownParametersFromNoisyLogs) {
  for (const IdentifyResult& r : RecoverOverSeeds(Example(), IdentifyMethod::kMultipleShooting, 40, 43)) {
    // Output error: the residuals are the sensor noise.
    const double sigma[] = {0.005, 0.002, 0.01, 0.01};
    for (std::size_t c = 0; c < r.channels.size(); ++c) EXPECT_NEAR(r.rms[c], sigma[c], 0.1 * sigma[c]) << r.channels[c];
  }
}

TEST(Identify, ShippedLogMeetsTheTargetsWithEveryTruthInsideTwoSigma) {
  const Example ex;
  const LogData log = ReadLog(ex.job.identify->log, ex.job.identify->layout);
  const IdentifyResult r = Identify(ex.job.plant, *ex.job.identify, log);
  ExpectAccurate(ex, r);
  for (double v : ZScores(ex, r)) EXPECT_LE(std::abs(v), 2.0);
}

TEST(Identify, SaysThatTheSmallPitchInertiaIsPoorlyDetermined) {
  const Example ex;
  const IdentifyResult r = Identify(ex.job.plant, ex.Spec(IdentifyMethod::kEquationError), ex.Log(13));
  const ParameterEstimate& ib = Estimate(r, "I_B");
  EXPECT_GT(ib.std_dev / ib.value, 0.1);  // I_B = 0.005 next to m_p L^2 = 7.5
  bool warned = false;
  for (const std::string& w : r.warnings) warned = warned || w.find("I_B is poorly determined") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Identify, APitchInertiaLargeEnoughToMatterIsRecoveredWithinFivePercent) {
  // A body with I_B = 2 kg m^2 (next to m_p L^2 = 7.5): now the data sees it.
  Example ex;
  Scenario& sc = const_cast<Scenario&>(ex.scenario());
  sc.plant.I_B = 2.0;
  for (IdentifyMethod method : {IdentifyMethod::kEquationError, IdentifyMethod::kMultipleShooting}) {
    IdentifySpec spec = ex.Spec(method);
    for (FreeParameter& f : spec.free) {
      if (std::string(kPlantParamNames[f.param]) == "I_B") f.upper = 10;  // the example's bound is 1
    }
    const IdentifyResult r = Identify(ex.job.plant, spec, ex.Log(16));
    ExpectAccurate(ex, r);
    const ParameterEstimate& ib = Estimate(r, "I_B");
    EXPECT_NEAR(ib.value, 2.0, 0.05 * 2.0);
    // (Coverage of +-2 sigma is checked over seeds by the recovery tests.)
    EXPECT_LT(ib.std_dev / ib.value, 0.05);
  }
}

TEST(Identify, SaysWhenALogWithoutExcitationIsTooPoor) {
  // The same closed loop with no excitation: settled, it carries little.
  Example ex;
  const_cast<Scenario&>(ex.scenario()).excitation = Excitation{};
  const IdentifyResult r = Identify(ex.job.plant, ex.Spec(IdentifyMethod::kEquationError), ex.Log(17));
  bool weak = false;
  for (const std::string& w : r.warnings) weak = weak || w.find("only weakly") != std::string::npos;
  EXPECT_TRUE(weak);
  EXPECT_GT(r.condition, 1e4);
  const ParameterEstimate& ib = Estimate(r, "I_B");
  EXPECT_GT(ib.std_dev, std::abs(ib.value) * 0.5);  // no precision claimed
}

TEST(Identify, RelativeStdSaysWhenTheStdExceedsTheValue) {
  EXPECT_EQ((ParameterEstimate{0, 1, 30, 0.3}).RelativeStd(), "1 %");
  EXPECT_EQ((ParameterEstimate{0, 1, 0, 0.05}).RelativeStd(), "> 100 %");
  EXPECT_EQ((ParameterEstimate{0, 1, -0.01, 0.05}).RelativeStd(), "> 100 %");
}

TEST(Identify, RefusesAStructurallyNonIdentifiableSet) {
  // Only I_C + 2K and I_C - I_A enter the equations.
  const Example ex;
  IdentifySpec spec = ex.Spec(IdentifyMethod::kEquationError);
  spec.free = {{kNumPlantParams - 6, 0.01, 0, 1}, {kNumPlantParams - 5, 0.01, 0, 1}, {kNumPlantParams - 3, 0.01, 0, 1}};
  ASSERT_STREQ(kPlantParamNames[spec.free[0].param], "K");
  ASSERT_STREQ(kPlantParamNames[spec.free[1].param], "I_A");
  ASSERT_STREQ(kPlantParamNames[spec.free[2].param], "I_C");
  try {
    Identify(ex.job.plant, spec, ex.Log(14));
    FAIL() << "identified a non-identifiable set";
  } catch (const NotIdentifiable& e) {
    EXPECT_NE(std::string(e.what()).find("K, I_A and I_C in proportion 1 : -2 : -2"), std::string::npos) << e.what();
  }
}

TEST(Identify, RobustLossResistsOutliers) {
  // 2 % of the samples with a 100-sigma spike on one channel; multiple
  // shooting, where each sample's misfit is a residual of its own.
  const Example ex;
  const LogData log = ex.Log(15, 0.02, 100);
  IdentifySpec plain = ex.Spec(IdentifyMethod::kMultipleShooting);
  plain.loss = LossType::kNone;
  IdentifySpec huber = plain;
  huber.loss = LossType::kHuber;
  huber.loss_scale = 2;
  const IdentifyResult rp = Identify(ex.job.plant, plain, log);
  const IdentifyResult rh = Identify(ex.job.plant, huber, log);
  ExpectAccurate(ex, rh);
  EXPECT_LT(Estimate(rh, "m_p").std_dev, 0.7 * Estimate(rp, "m_p").std_dev);
  for (double v : ZScores(ex, rh)) EXPECT_LE(std::abs(v), 2.5);
}

}  // namespace
}  // namespace twbmr
