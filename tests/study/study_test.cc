// The arithmetic of studies: a sweep's front, the budget a search strategy
// spends, against values worked out by hand, and the strategy a sweep picks.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "io/yaml_reader.h"
#include "study/search_strategy.h"
#include "study/sweep.h"
#include "tuner/tuner.h"

namespace twbmr {
namespace {

SweepPoint At(double value, double swept, double settle, bool up = true) {
  SweepPoint p;
  p.value = value;
  p.swept = swept;
  p.settle = settle;
  p.up = up;
  p.front = up ? settle : NAN;
  return p;
}

// For each bound the fastest set of the sweep that meets it: a looser
// bound's own slower set is beaten by a tighter one's, a set over its own
// bound counts only for looser ones, a fallen set for none.
TEST(Sweep, TheFrontIsTheFastestSetOfTheSweepWithinEachBound) {
  std::vector<SweepPoint> points = {At(0.2, 0.19, 5), At(0.3, 0.25, 3), At(0.4, 0.41, 2), At(0.5, 0.3, 4),
                                    At(0.6, 0.1, 1, false)};
  FillFront(&points);
  EXPECT_EQ(points[0].front, 5);
  EXPECT_EQ(points[1].front, 3);
  EXPECT_EQ(points[2].front, 3);  // its own 2 s set overshoots 0.41 > 0.4
  EXPECT_EQ(points[3].front, 2);
  EXPECT_EQ(points[4].front, 2);  // the fallen set counts for none
  std::vector<SweepPoint> none = {At(0.1, 0.2, 1)};
  FillFront(&none);
  EXPECT_TRUE(std::isnan(none[0].front));
}

// 1000 evaluations, 30.3 % screening, 24 starts of one subplex: 29 each
// ((1000 - 303) / 24, rounded down), the screening takes the rest, 304.
TEST(SearchStrategy, APosedStageSpendsExactlyItsBudget) {
  StageSpec stage;
  stage.name = "s";
  Strategy s;
  s.name = "screen_sbplx";
  s.screen = 0.303;
  s.starts = 24;
  OptimizerSpec sbplx;
  sbplx.algorithm = "LN_SBPLX";
  s.optimizers = {{sbplx, 1.0}};
  const StageSpec posed = Posed(stage, s, 1000);
  EXPECT_EQ(posed.screen, 304);
  EXPECT_EQ(posed.starts, 24);
  ASSERT_EQ(posed.optimizers.size(), 1u);
  EXPECT_EQ(posed.optimizers[0].max_evals, 29);
  EXPECT_EQ(StageBudget(posed), 1000);
  // Two optimizers sharing 40 : 60 of each start's 29: 11 and the rest, 18.
  s.optimizers = {{sbplx, 0.4}, {sbplx, 0.6}};
  const StageSpec shared = Posed(stage, s, 1000);
  EXPECT_EQ(shared.optimizers[0].max_evals, 11);
  EXPECT_EQ(shared.optimizers[1].max_evals, 18);
  EXPECT_EQ(StageBudget(shared), 1000);
}

// A strategy races and forks its starts as it says, whatever the stage it
// poses does: the stage's forks are not carried into a strategy without them.
TEST(SearchStrategy, APosedStageRacesAndForksAsTheStrategySays) {
  StageSpec stage;
  stage.name = "s";
  stage.halving = true;
  stage.fork_spread = 0.05;
  Strategy s;
  s.name = "plain";
  OptimizerSpec sbplx;
  sbplx.algorithm = "LN_SBPLX";
  s.optimizers = {{sbplx, 1.0}};
  const StageSpec plain = Posed(stage, s, 1000);
  EXPECT_FALSE(plain.halving);
  EXPECT_EQ(plain.fork_spread, 0);
  s.halving = true;
  s.fork_spread = 0.02;
  const StageSpec raced = Posed(stage, s, 1000);
  EXPECT_TRUE(raced.halving);
  EXPECT_EQ(raced.fork_spread, 0.02);
}

// A strategy's optimizer takes a stage optimizer's keys with their checks,
// its evaluations from its share: max_evals is refused by name and line.
TEST(SearchStrategy, AStrategysOptimizerReadsAStagesKeysButNotItsBudget) {
  const Strategy s = ReadStrategy(MapReader(YAML::Load("name: local\n"
                                                       "starts: 3\n"
                                                       "optimizers: [{algorithm: LN_SBPLX, initial_step: 0.05}]\n"),
                                            "strategies[0]", "search.yaml"));
  ASSERT_EQ(s.optimizers.size(), 1u);
  EXPECT_EQ(s.optimizers[0].spec.algorithm, "LN_SBPLX");
  EXPECT_EQ(s.optimizers[0].spec.initial_step, 0.05);
  EXPECT_EQ(s.optimizers[0].share, 1.0);
  const auto message = [](const std::string& optimizer) {
    try {
      ReadStrategy(MapReader(YAML::Load("name: x\noptimizers:\n  - " + optimizer + "\n"), "strategies[0]",
                             "search.yaml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string budget = message("{algorithm: LN_SBPLX, max_evals: 100}");
  EXPECT_NE(budget.find("search.yaml:3:"), std::string::npos) << budget;
  EXPECT_NE(budget.find("strategies[0].optimizers[0].max_evals"), std::string::npos) << budget;
  const std::string step = message("{algorithm: LN_SBPLX, initial_step: 2}");
  EXPECT_NE(step.find("initial_step"), std::string::npos) << step;
  EXPECT_NE(step.find("must be in (0, 1]"), std::string::npos) << step;
}

// A sweep searches a stage that one of a strategies file's bounded problems
// poses (the same job, the same stage, with a bound) with the file's
// sweep_strategy, and any other stage, an unbounded problem's stage, another
// job's stage or a missing file with the stage's own search ("").
TEST(SearchStrategy, ASweepDefaultsToTheStrategyNamedForTheBoundedProblemsOfItsStage) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("twbmr_strategy_" + std::to_string(::getpid()));
  fs::create_directories(dir / "jobs");
  const std::string job = (dir / "jobs" / "a.yaml").string(), other = (dir / "jobs" / "b.yaml").string();
  std::ofstream(job) << "# a job\n";
  std::ofstream(other) << "# another\n";
  const std::string file = (dir / "strategies.yaml").string();
  std::ofstream(file) << "problems:\n"
                         "  - {name: p, job: jobs/a.yaml, stage: inner}\n"
                         "  - {name: q, job: jobs/a.yaml, stage: inner, bound: {overshoot_alpha: 0.4}}\n"
                         "  - {name: r, job: jobs/a.yaml, stage: outer}\n"
                         "sweep_strategy: the_winner\n"
                         "strategies: []\n";
  EXPECT_EQ(SweepDefaultStrategy(file, job, "inner"), "the_winner");
  EXPECT_EQ(SweepDefaultStrategy(file, (dir / "jobs" / ".." / "jobs" / "a.yaml").string(), "inner"), "the_winner");
  EXPECT_EQ(SweepDefaultStrategy(file, job, "outer"), "");  // posed without a bound
  EXPECT_EQ(SweepDefaultStrategy(file, other, "inner"), "");
  EXPECT_EQ(SweepDefaultStrategy((dir / "none.yaml").string(), job, "inner"), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace twbmr
