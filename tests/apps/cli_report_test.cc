// The twbmr executable as a user runs it: report, robustness, export, poles and sweep.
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

// The rows of a sweep of the small job's balancing stage into a fresh
// folder (none when the command failed); r: how it ended.
std::vector<std::array<double, 6>> SweepSmallJob(const std::string& folder, const std::string& args, Result* r) {
  const std::string out = FreshDir(folder);
  *r = RunTwbmr("sweep " + kSource + "/tests/data/tune_small.yaml --stage balancing " + args + " --quiet --out " + out);
  return r->status == 0 ? SweepRows(out) : std::vector<std::array<double, 6>>{};
}

TEST(Cli, OvershootSweepHonoursEachBoundAndItsFrontNeverRises) {
  Result r;
  const auto rows = SweepSmallJob("sweep_front", "--requirement overshoot_alpha --values 0.9,0.6,0.75", &r);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(rows.size(), 3u);
  const int by_bound[] = {1, 2, 0};  // 0.6, 0.75, 0.9: the rows keep the command's order
  for (int k = 0; k < 3; ++k) {
    const auto& [bound, up, settle, overshoot, peak, front] = rows[by_bound[k]];
    ASSERT_EQ(up, 1) << "bound " << bound;
    EXPECT_LE(overshoot, bound) << "the bound is hard";
    EXPECT_LE(front, settle) << "the front is at least as good as the bound's own run";
    if (k > 0) {
      EXPECT_LE(settle, rows[by_bound[k - 1]][2]) << "bound " << bound << ": its own set settles no later than the tighter bound's";
    }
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
  Result r;
  const auto rows = SweepSmallJob("sweep_torque", "--torque-limits 40,400 --settle 3.5", &r);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) EXPECT_LE(row[4], row[0] + 1e-9) << "peak torque above the limit " << row[0];
  EXPECT_NE(r.output.find("torque limit"), std::string::npos) << r.output;
}

}  // namespace
