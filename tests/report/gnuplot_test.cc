// Figures drawn by several gnuplot processes at once are the bytes one
// process draws, and the folder holds what one process leaves: the figures,
// figures.gp (the whole script) and gnuplot.log, nothing of the parts.
#include "report/gnuplot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace twbmr {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::set<std::string> Names(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Three figures; the second sets a log scale it unsets again, the third
// would be drawn differently if it leaked.
std::vector<std::string> Figures() {
  return {GnuplotOutput("a.png") + "plot x*x title 'square'\n",
          GnuplotOutput("b.png") + "set logscale y\nplot [1:10] exp(x) title 'exp'\nunset logscale y\n",
          GnuplotOutput("c.png") + "plot [1:10] x title 'line'\n"};
}

std::string Fresh(const std::string& name) {
  const std::string dir = testing::TempDir() + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Gnuplot, FiguresDrawnByTwoProcessesAreTheBytesOneDraws) {
  const std::string one = Fresh("gnuplot_one"), two = Fresh("gnuplot_two");
  ASSERT_EQ(RunGnuplot(one, GnuplotPreamble(), Figures(), 1), "");
  ASSERT_EQ(RunGnuplot(two, GnuplotPreamble(), Figures(), 2), "");
  const std::set<std::string> expected = {"a.png", "b.png", "c.png", "figures.gp", "gnuplot.log"};
  EXPECT_EQ(Names(one), expected);
  EXPECT_EQ(Names(two), expected) << "a part's script or log was left behind";
  for (const std::string& f : expected) EXPECT_EQ(Read(one + "/" + f), Read(two + "/" + f)) << f;
  EXPECT_GT(Read(two + "/c.png").size(), 1000u);
  // A figure drawn after b.png in one process, and first in the other, is
  // the same: what b.png set was unset. The whole script is what a user runs.
  std::string whole = GnuplotPreamble();
  for (const std::string& f : Figures()) whole += f;
  EXPECT_EQ(Read(two + "/figures.gp"), whole);
}

TEST(Gnuplot, MoreProcessesThanFiguresDrawEachOnce) {
  const std::string one = Fresh("gnuplot_one_b"), many = Fresh("gnuplot_many");
  ASSERT_EQ(RunGnuplot(one, GnuplotPreamble(), Figures(), 1), "");
  ASSERT_EQ(RunGnuplot(many, GnuplotPreamble(), Figures(), 8), "");
  EXPECT_EQ(Names(many), Names(one));
  EXPECT_EQ(Read(many + "/b.png"), Read(one + "/b.png"));
}

}  // namespace
}  // namespace twbmr
