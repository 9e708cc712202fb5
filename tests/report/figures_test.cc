#include "report/figures.h"

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "core/simulator.h"
#include "io/run_csv.h"
#include "io/job_reader.h"
#include "tests/temp_file.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;

// The error's text for a figures file, with its path as FILE; "" when it reads.
std::string ReadError(const std::string& text) {
  const std::string path = WriteTemp(text);
  std::string what;
  try {
    ReadFiguresFile(path);
  } catch (const InputError& e) {
    what = e.what();
    what.replace(what.find(path), path.size(), "FILE");
  }
  std::remove(path.c_str());
  return what;
}

// A figures file of one figure of one panel; `keys` are its own lines.
std::string OneFigure(const std::string& keys) {
  return "figures:\n  - " + keys + "    panels: [{curves: [{scenario: balance, y: alpha, title: a}]}]\n";
}

TEST(FiguresFile, MistakesNameTheLineAndKey) {
  EXPECT_EQ(ReadError(OneFigure("file: ../up.png\n    heading: h\n")),
            "FILE:2:11: figures[0].file: expected a .png name of letters, digits and _.+- in the report's folder, got '../up.png'");
  EXPECT_NE(ReadError(OneFigure("file: a/b.png\n    heading: h\n")).find("in the report's folder"),
            std::string::npos);
  EXPECT_NE(ReadError(OneFigure("file: a.png\n    heading: \"{balance.tilt}\"\n"))
                .find("FILE:3:14: figures[0].heading: '{balance.tilt}': braces must hold SCENARIO.QUANTITY"),
            std::string::npos);
  EXPECT_NE(ReadError(OneFigure("file: a.png\n    heading: \"{balance.alpha0\"\n")).find("braces"),
            std::string::npos);
  EXPECT_EQ(ReadError("figures:\n  - file: a.png\n    heading: h\n    panels:\n"
                      "      - {curves: [{scenario: balance, y: alpha, title: a}]}\n"
                      "      - {curves: [{scenario: balance, y: v, title: v}]}\n"),
            "FILE:5:7: figures[0].panels: 2 panels do not fit a 1 by 1 layout");
  EXPECT_NE(ReadError(OneFigure("file: a.png\n    heading: h\n    layout: [2, 0.5]\n")).find("whole numbers"),
            std::string::npos);
  EXPECT_NE(ReadError("pictures:\n  - {file: sweep/a.svg, heading: h}\n").find("expected a .png name"), std::string::npos);
  EXPECT_EQ(ReadError("pictures:\n  - {file: sweep/a.png, heading: h}\n"), "");
}

// The text of the paper's figures says what the paper's scenarios do
// (Section 4: balancing from 1 rad, a 1 m/s line from (-1, -1), the
// disturbance sin(40 t), the payload of 33 kg).
TEST(Figures, ThePapersFiguresAreTitledFromItsScenarios) {
  const Job job = LoadJob(kSource + "/configs/paper.yaml");
  const std::vector<Figure> figures = FiguresOf(ReadFiguresFile(kSource + "/configs/paper_figures.yaml"), job);
  ASSERT_EQ(figures.size(), 6u);
  EXPECT_EQ(figures[0].heading, "Fig. 3: Balancing from alpha(0) = 1 rad");
  EXPECT_EQ(figures[1].heading, "Fig. 4: Tracking a 1 m/s line from (-1, -1)");
  EXPECT_EQ(figures[2].heading, "Fig. 5: tracking under d = 1 sin(40 t) on u1");
  EXPECT_EQ(figures[3].heading, "Fig. 6: d = 1 sin(40 t) on u1 and m_p = 33 kg");
  EXPECT_EQ(figures[4].needs, (std::vector<std::string>{"compare", "compare_hsmc", "compare_dist", "compare_dist_hsmc"}));
}

TEST(Figures, AFigureNamingAScenarioTheJobLacksIsRefusedWithItsLine) {
  const std::string path = WriteTemp("figures:\n  - file: a.png\n    heading: h\n"
                                     "    panels: [{curves: [{scenario: turn, y: alpha, title: a}]}]\n");
  const FiguresFile file = ReadFiguresFile(path);
  std::remove(path.c_str());
  const Job job = LoadJob(kSource + "/configs/paper.yaml");
  try {
    FiguresOf(file, job);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:5: figures[0]: scenario 'turn' is not a scenario of"), std::string::npos)
        << e.what();
  }
}

// gnuplot keeps a label, title or range from one plot to the next: a panel
// that gives none must not show the one before it.
TEST(Figures, EachPanelShowsOnlyItsOwnLabelsTitleAndRange) {
  const std::string path = WriteTemp(
      "figures:\n  - file: a.png\n    heading: h\n    layout: [1, 2]\n    panels:\n"
      "      - {title: first, ylabel: tilt, xrange: [0, 0.5], curves: [{scenario: balance, y: alpha, title: a}]}\n"
      "      - {curves: [{scenario: balance, x: x, y: y, title: path}]}\n");
  const FiguresFile file = ReadFiguresFile(path);
  std::remove(path.c_str());
  const std::string script = FiguresOf(file, LoadJob(kSource + "/configs/paper.yaml"))[0].script;
  const std::size_t second = script.find("plot", script.find("plot") + 4);
  ASSERT_NE(second, std::string::npos) << script;
  const std::string before_second = script.substr(script.find("set xrange [*:*]"), second);
  EXPECT_NE(script.find("set xrange [0:0.5]\nplot"), std::string::npos) << script;
  EXPECT_NE(before_second.find("unset ylabel"), std::string::npos) << script;
  EXPECT_NE(before_second.find("unset title"), std::string::npos) << script;
  // The run CSV's columns x and y are its second and third (t first).
  EXPECT_NE(script.find("'data/balance.csv' using 2:3 with lines lw 2 title 'path'"), std::string::npos) << script;
}

// The columns a scenario's figure plots, by the names the run CSV writer
// gives them (its header, not the figure code's column numbers): the three
// tracking errors, tilt, speed and both wheel torques, against t.
TEST(Figures, AScenarioFigureDrawsErrorsTiltSpeedAndTorques) {
  const Figure f = ScenarioFigure("a'b");
  EXPECT_EQ(f.file, "scenario_a%27b.png");
  EXPECT_EQ(f.needs, std::vector<std::string>{"a'b"});
  EXPECT_NE(f.script.find("set multiplot layout 3,1 title 'Scenario a''b'"), std::string::npos) << f.script;
  const Job job = LoadJob(kSource + "/configs/paper.yaml");
  Scenario sc = job.scenarios.front();
  sc.duration = 0.002;
  const std::string csv = FormatRunCsv(RecordRun(job.plant, *job.gains, sc));
  std::vector<std::string> header;
  std::stringstream first(csv.substr(0, csv.find('\n')));
  for (std::string name; std::getline(first, name, ',');) header.push_back(name);
  std::set<std::string> plotted;
  const std::regex using_column("using (\\d+):(\\d+) ");
  for (auto it = std::sregex_iterator(f.script.begin(), f.script.end(), using_column); it != std::sregex_iterator(); ++it) {
    const std::size_t x = std::stoul((*it)[1]), y = std::stoul((*it)[2]);
    ASSERT_GE(x, 1u);
    ASSERT_LE(y, header.size()) << f.script;
    EXPECT_EQ(header[x - 1], "t");
    plotted.insert(header[y - 1]);
  }
  EXPECT_EQ(plotted, (std::set<std::string>{"e_x", "e_y", "e_beta", "alpha", "v", "T_L", "T_R"}));
}

}  // namespace
}  // namespace twbmr
