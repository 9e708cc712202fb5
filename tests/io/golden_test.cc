// The simulator run from job files against cases computed by an independent
// implementation of the model (docs/model.md), public cases copied into tests/data/golden.
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/csv_table.h"

#include "core/simulator.h"
#include "io/job_reader.h"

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
  std::ostringstream shown;
  shown << std::scientific << worst;
  RecordProperty("worst_scaled_difference", shown.str());
}

INSTANTIATE_TEST_SUITE_P(Public, GoldenCase, ::testing::Values("balance_golden", "line_golden", "sgn_golden", "sensors_golden",
                                                         "filter_actuator_golden"));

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
