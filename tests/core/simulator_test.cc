#include "core/simulator.h"

#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "objectives/metrics.h"
#include "tuner/job_reader.h"
#include "tuner/run_csv.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

std::vector<std::map<std::string, double>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, double> row;
    std::string cell;
    for (std::size_t i = 0; std::getline(ls, cell, ','); ++i) row[header.at(i)] = std::stod(cell);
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
                                              {"e_x", u.e_x}, {"e_y", u.e_y}, {"e_beta", u.e_beta}};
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
  RecordProperty("worst_scaled_difference", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Public, GoldenCase, ::testing::Values("balance_golden", "line_golden"));

Scenario Tilted(double alpha) {
  Scenario sc;
  sc.name = "t";
  sc.duration = 3;
  sc.initial[kAlpha] = alpha;
  return sc;
}

Gains GoldenGains() {
  return {0.5, 1.5, 1.9, 0.05, 3.6, 0.3, 2.0, 3.4, 4.9, 1.0, 5.0, 0.44, 0.29};
}

TEST(Simulator, MirroredStartGivesTheMirroredTrajectory) {
  const PlantParams p;
  Scenario a;
  a.name = "a";
  a.duration = 3;
  a.initial << -0.4, 0.3, 0.5, 0.6, 0.1, 0.2, -0.3;
  a.reference = Reference{ReferenceType::kLine, 0.2, -0.1, 0.3, 0.8, 1.0};
  a.controller.boundary_layer = 0.05;
  Scenario b = a;
  b.initial[kY] = -a.initial[kY];
  b.initial[kBeta] = -a.initial[kBeta];
  b.initial[kBetaDot] = -a.initial[kBetaDot];
  b.reference.y0 = -a.reference.y0;
  b.reference.heading = -a.reference.heading;
  const auto ra = RecordRun(p, GoldenGains(), a);
  const auto rb = RecordRun(p, GoldenGains(), b);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 0; k < ra.size(); k += 10) {
    EXPECT_NEAR(rb[k].s[kX], ra[k].s[kX], 1e-9);
    EXPECT_NEAR(rb[k].s[kY], -ra[k].s[kY], 1e-9);
    EXPECT_NEAR(rb[k].s[kBeta], -ra[k].s[kBeta], 1e-9);
    EXPECT_NEAR(rb[k].s[kAlpha], ra[k].s[kAlpha], 1e-9);
    EXPECT_NEAR(rb[k].control.T_L, ra[k].control.T_R, 1e-7 * (1 + std::abs(ra[k].control.T_R)));
    EXPECT_NEAR(rb[k].control.T_R, ra[k].control.T_L, 1e-7 * (1 + std::abs(ra[k].control.T_L)));
  }
  EXPECT_GT(std::abs(ra.back().s[kY]), 1e-3);  // the case is not trivially symmetric
}

TEST(Simulator, RowCountIsDurationOverTsPlusOne) {
  Scenario sc = Tilted(0.3);
  sc.duration = 0.5;
  sc.controller.boundary_layer = 0.05;
  RunSummary s;
  EXPECT_EQ(RecordRun(PlantParams{}, GoldenGains(), sc, &s).size(), 501u);
  EXPECT_EQ(s.outcome, Outcome::kCompleted);
}

TEST(Simulator, UncontrolledRobotFallsAndTheLastRowIsTheFirstFallenState) {
  Scenario sc = Tilted(0.1);
  Gains zero{};  // denominator zero: singular on the first sample
  RunSummary s;
  RecordRun(PlantParams{}, zero, sc, &s);
  EXPECT_EQ(s.outcome, Outcome::kSingular);
  EXPECT_EQ(s.rows, 1);

  // Torque limit so small that the robot cannot be caught.
  sc.controller.torque_limit = 0.01;
  const auto rows = RecordRun(PlantParams{}, GoldenGains(), sc, &s);
  EXPECT_EQ(s.outcome, Outcome::kFell);
  EXPECT_GE(std::abs(rows.back().s[kAlpha]), M_PI / 2);
  EXPECT_LT(std::abs(rows[rows.size() - 2].s[kAlpha]), M_PI / 2);
}

TEST(Simulator, TorqueLimitClampsEachWheel) {
  Scenario sc = Tilted(0.8);
  sc.controller.torque_limit = 30;
  sc.controller.boundary_layer = 0.05;
  for (const Sample& r : RecordRun(PlantParams{}, GoldenGains(), sc)) {
    ASSERT_LE(std::abs(r.control.T_L), 30.0);
    ASSERT_LE(std::abs(r.control.T_R), 30.0);
    ASSERT_DOUBLE_EQ(r.control.u1, r.control.T_L + r.control.T_R);
  }
}

TEST(Simulator, DisturbanceMovesTheTrajectory) {
  Scenario sc = Tilted(0.5);
  sc.controller.boundary_layer = 0.05;
  Scenario d = sc;
  d.disturbance = Disturbance{Channel::kU1, 5.0, 40.0, 0.0};
  const auto a = RecordRun(PlantParams{}, GoldenGains(), sc);
  const auto b = RecordRun(PlantParams{}, GoldenGains(), d);
  EXPECT_GT(std::abs(a[500].s[kAlpha] - b[500].s[kAlpha]), 1e-6);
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
  // alpha comes within 0.02 rad and stays there
  std::size_t first_in = rows.size();
  for (std::size_t k = rows.size(); k-- > 0;) {
    if (std::abs(rows[k].s[kAlpha]) > 0.02) break;
    first_in = k;
  }
  EXPECT_LT(rows[first_in].t, 9.0);
}

}  // namespace
}  // namespace twbmr
