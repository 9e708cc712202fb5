// Runs the whole bad-input corpus (tests/bad_inputs/cases.txt) through the
// twbmr executable, each case under `ulimit -v` and `timeout`: every case
// exits 2 within its bounds with one message naming file, line and key or
// column, leaves earlier results untouched and no temporary file, and dies
// of no signal.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/apps/run_twbmr.h"

namespace {

using namespace twbmr_test;

namespace fs = std::filesystem;

struct Case {
  std::string name, args, expected;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<Case> LoadCases() {
  std::vector<Case> cases;
  std::ifstream in(kSource + "/tests/bad_inputs/cases.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('|');
    const auto b = line.find('|', a + 1);
    cases.push_back({Trim(line.substr(0, a)), Trim(line.substr(a + 1, b - a - 1)), Trim(line.substr(b + 1))});
  }
  return cases;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// Every case ends well within these: 2 GiB of address space, 60 s.
constexpr long kMemoryBoundKiB = 2L << 20;
constexpr int kSecondsBound = 60;

// AddressSanitizer reserves terabytes of address space for its shadow
// memory at start-up: under it (scripts/sanitize.sh) only the time bound
// holds; the memory bound is the normal build's.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kBoundAddressSpace = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kBoundAddressSpace = false;
#else
constexpr bool kBoundAddressSpace = true;
#endif
#else
constexpr bool kBoundAddressSpace = true;
#endif

std::string Bounds() {
  const std::string time = "timeout -s KILL " + std::to_string(kSecondsBound) + " ";
  return kBoundAddressSpace ? "ulimit -v " + std::to_string(kMemoryBoundKiB) + " && " + time : time;
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsTwoWithOneMessageAndLeavesEarlierResults) {
  const Case& c = GetParam();
  const fs::path tmp = fs::path(testing::TempDir()) / ("bad_input_" + c.name);
  fs::remove_all(tmp);
  fs::create_directories(tmp / "dir");
  const std::string earlier = "an earlier result\n";
  std::ofstream(tmp / "out") << earlier;
  std::ofstream(tmp / "dir" / "gains.yaml") << earlier;
  const std::string args = Replace(Replace(c.args, "{OUT}", (tmp / "out").string()), "{DIR}", (tmp / "dir").string());

  // Hostile input: under a bound on memory and on time, so that a case
  // that would allocate without limit or run on fails here, not the machine.
  const std::string cmd = "cd '" + kSource + "' && " + Bounds() + kExe + " " + args + " 2>'" + (tmp / "stderr").string() +
                          "' >/dev/null";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc)) << c.name << " died of a signal";
  ASSERT_NE(WEXITSTATUS(rc), 137) << c.name << " ran past " << kSecondsBound << " s";
  EXPECT_EQ(WEXITSTATUS(rc), 2) << c.name;
  const std::string err = ReadAll(tmp / "stderr");
  EXPECT_NE(err.find(c.expected), std::string::npos) << c.name << ": " << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << c.name << ": one message, got: " << err;
  EXPECT_EQ(ReadAll(tmp / "out"), earlier) << c.name;
  EXPECT_EQ(ReadAll(tmp / "dir" / "gains.yaml"), earlier) << c.name;
  // Nothing else was written: no temporary files left behind either.
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(tmp)) files += e.is_regular_file();
  EXPECT_EQ(files, 3) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(LoadCases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

// Every input file of the corpus is exercised by a case, and no two cases
// share a name (their results would overwrite each other).
TEST(BadInputCorpus, EveryFileOfTheCorpusIsExercisedByACase) {
  const std::vector<Case> cases = LoadCases();
  std::set<std::string> names;
  for (const Case& c : cases) EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
  for (const auto& e : fs::directory_iterator(kSource + "/tests/bad_inputs")) {
    const std::string file = e.path().filename().string();
    if (file == "cases.txt") continue;
    const bool used = std::any_of(cases.begin(), cases.end(),
                                  [&](const Case& c) { return c.args.find("tests/bad_inputs/" + file) != std::string::npos; });
    EXPECT_TRUE(used) << file << " is in the corpus but no case runs it";
  }
}

}  // namespace
