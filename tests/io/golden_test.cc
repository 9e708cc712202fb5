// The simulator run from job files against cases computed by an independent
// implementation of the model (docs/model.md), public cases copied into tests/data/golden.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/csv_table.h"

#include "core/simulator.h"
#include "io/job_reader.h"
#include "objectives/metrics.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

std::vector<std::map<std::string, double>> ReadCsv(const std::string& path) {
  const CsvTable table = ReadCsvTable(path);
  std::vector<std::map<std::string, double>> rows;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    std::map<std::string, double> row;
    for (const std::string& name : table.header) row[name] = table.Number(k, name);
    rows.push_back(row);
  }
  return rows;
}

double Column(const Sample& r, const std::string& c) {
  if (c == "t") return r.t;
  for (int i = 0; i < kStateSize; ++i) {
    if (c == kStateNames[i]) return r.s[i];
  }
  const ControlOutput& u = r.control;
  const std::map<std::string, double> rest = {{"u1", u.u1},   {"u2", u.u2},   {"T_L", u.T_L},       {"T_R", u.T_R},
                                              {"e_x", u.e_x}, {"e_y", u.e_y}, {"e_beta", u.e_beta},
                                              {"wheel_L", r.wheel_L}, {"wheel_R", r.wheel_R}};
  return rest.at(c);
}

class GoldenCase : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenCase, AgreesWithTheReferenceToRoundOff) {
  const std::string base = kSource + "/tests/data/golden/" + GetParam();
  const Job job = LoadJob(base + ".yaml");
  const std::vector<Sample> rows = RecordRun(job.plant, *job.gains, job.scenarios.front());
  const auto ref = ReadCsv(base + ".csv");
  ASSERT_EQ(rows.size(), ref.size());
  double worst = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (const auto& [name, value] : ref[k]) {
      const double d = std::abs(Column(rows[k], name) - value) / std::max(1.0, std::abs(value));
      worst = std::max(worst, d);
      ASSERT_LE(d, 1e-9) << "row " << k << " column " << name;
    }
  }
  std::ostringstream shown;
  shown << std::scientific << worst;
  RecordProperty("worst_scaled_difference", shown.str());
}

INSTANTIATE_TEST_SUITE_P(Public, GoldenCase, ::testing::Values("balance_golden", "line_golden", "sgn_golden", "sensors_golden",
                                                         "filter_actuator_golden", "motor_voltage_golden"));

// The largest difference of any column of a row, scaled as the golden cases are.
double RowDifference(const Sample& a, const Sample& b) {
  double worst = 0;
  for (const char* name : {"x", "y", "beta", "alpha", "v", "alpha_dot", "beta_dot", "u1", "u2", "T_L", "T_R"}) {
    const double x = Column(a, name), y = Column(b, name);
    worst = std::max(worst, std::abs(x - y) / std::max(1.0, std::abs(y)));
  }
  return worst;
}

// The current-driven motor with friction, encoders and a chattering
// boundary layer makes a loop whose own round-off grows: the same run from
// alpha(0) one ulp higher differs by 1e-10 at about 0.45 s, 1e-9 at 1.45 s
// and by O(1) in the torques at 2.6 s. Two correct implementations can
// agree only as closely as a one-ulp perturbation of either, so the case is
// compared to 1e-9 while that perturbation stays below 1e-10, then to
// within 30 times the perturbation's own difference while it stays below
// 1e-3, and in the robot's motion (5e-2) after that.
TEST(MotorGolden, AgreesWithTheReferenceAsCloselyAsItsRoundOffAllows) {
  const std::string base = kSource + "/tests/data/golden/motor_golden";
  const Job job = LoadJob(base + ".yaml");
  const Scenario& sc = job.scenarios.front();
  const std::vector<Sample> rows = RecordRun(job.plant, *job.gains, sc);
  Scenario nudged = sc;
  nudged.initial[kAlpha] = std::nextafter(sc.initial[kAlpha], 1.0);
  const std::vector<Sample> other = RecordRun(job.plant, *job.gains, nudged);
  const CsvTable ref = ReadCsvTable(base + ".csv");
  ASSERT_EQ(rows.size(), ref.rows.size());
  ASSERT_EQ(other.size(), rows.size());
  std::size_t exact_rows = 0, conditioned_rows = 0;
  double worst_ratio = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double ulp = RowDifference(rows[k], other[k]);
    double worst = 0;
    for (const std::string& name : ref.header) {
      const double value = ref.Number(k, name);
      const double d = std::abs(Column(rows[k], name) - value) / std::max(1.0, std::abs(value));
      if (ulp >= 1e-3 && (name == "x" || name == "y" || name == "beta" || name == "alpha" || name == "v")) {
        ASSERT_LE(d, 5e-2) << "row " << k << " column " << name;
      }
      if (name != "t") worst = std::max(worst, d);
    }
    if (ulp < 1e-10) {
      ASSERT_LE(worst, 1e-9) << "row " << k;
      ++exact_rows;
    } else if (ulp < 1e-3) {
      ASSERT_LE(worst, 30 * ulp) << "row " << k << ": a one-ulp perturbation differs by " << ulp;
      worst_ratio = std::max(worst_ratio, worst / ulp);
      ++conditioned_rows;
    }
  }
  // The perturbation grows as the golden case says it does.
  EXPECT_GE(exact_rows, 400u);
  EXPECT_GE(exact_rows + conditioned_rows, 2000u);
  RecordProperty("rows_to_1e-9", static_cast<int>(exact_rows));
  RecordProperty("worst_ratio_to_one_ulp", std::to_string(worst_ratio));
}

TEST(PaperJob, StartingGainsBalanceFromOneRadian) {
  const Job job = LoadJob(kSource + "/configs/paper.yaml");
  const Scenario* sc = job.FindScenario("balance");
  ASSERT_NE(sc, nullptr);
  ASSERT_DOUBLE_EQ(sc->initial[kAlpha], 1.0);
  RunSummary s;
  const auto rows = RecordRun(job.plant, *job.gains, *sc, &s);
  EXPECT_EQ(s.outcome, Outcome::kCompleted);
  EXPECT_DOUBLE_EQ(rows.back().t, 10.0);
  // alpha comes within 0.02 rad (the angle band) and stays there after
  // about 3.2 s, as docs/tuning.md says; the run's settle_alpha metric,
  // accumulated as the lanes run, finds the same row.
  std::size_t first_in = rows.size();
  for (std::size_t k = rows.size(); k-- > 0;) {
    if (std::abs(rows[k].s[kAlpha]) > Bands{}.angle) break;
    first_in = k;
  }
  ASSERT_LT(first_in, rows.size());
  EXPECT_NEAR(rows[first_in].t, 3.2, 0.05);
  const RunMetrics m = EvaluateScenario(job.plant, *job.gains, *sc);
  EXPECT_NEAR(m.signal[kSigAlpha].settle, rows[first_in].t, job.controller.Ts + 1e-12);
}

}  // namespace
}  // namespace twbmr
