// Runs the whole bad-input corpus (tests/bad_inputs/cases.txt) through the
// twbmr executable, each case under a bound on address space and on time:
// every case exits 2 within its bounds with one message naming file, line
// and key or column, leaves earlier results untouched and no temporary file,
// and dies of no signal. Then the hostile corpus (tests/bad_inputs/hostile.txt):
// quotes, shell and gnuplot syntax in paths and names, links, FIFOs and
// devices at output paths; each exits as it says, runs nothing (no marker
// file appears anywhere), writes nothing outside its output folder, changes
// no link's target and replaces no FIFO or device.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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

Limits Bounds() { return {kBoundAddressSpace ? kMemoryBoundKiB : 0, kSecondsBound}; }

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
  std::vector<std::string> words = SplitWords(args);
  words.insert(words.begin(), kExe);
  const int status = RunProgram(words, kSource, "/dev/null", (tmp / "stderr").string(), Bounds()).status;
  ASSERT_NE(status, 137) << c.name << " ran past " << kSecondsBound << " s";
  ASSERT_LT(status, 128) << c.name << " died of signal " << status - 128;
  EXPECT_EQ(status, 2) << c.name;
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

// A hostile case: name | setup | arguments | exit status | text the output
// must contain. In the setup and the arguments, {SRC} is the source tree,
// {TMP} the case's own folder (the working directory, emptied first) and
// %XX a byte in hex (%0A a line break). The setup is a list of
// `link:PATH` (a symbolic link at PATH to {TMP}/target), `fifo:PATH`,
// `device:PATH` (a character device with /dev/null's numbers, made here and
// never under /dev) and `copy:FROM>TO`; an empty setup is `-`.
struct HostileCase {
  std::string name, setup, args, expected;
  int status = 0;
};

void PrintTo(const HostileCase& c, std::ostream* os) { *os << c.name; }

std::string Unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<HostileCase> LoadHostileCases() {
  std::vector<HostileCase> cases;
  std::ifstream in(kSource + "/tests/bad_inputs/hostile.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::size_t at = 0;
    for (std::size_t bar; f.size() < 4 && (bar = line.find(" | ", at)) != std::string::npos; at = bar + 3) {
      f.push_back(Trim(line.substr(at, bar - at)));
    }
    f.push_back(Trim(line.substr(at)));
    // A line that is not five fields becomes a case that fails, naming it.
    if (f.size() != 5) cases.push_back({"malformed_line_" + std::to_string(cases.size()), "-", "", line, -1});
    else cases.push_back({f[0], f[1], f[2], f[4], std::stoi(f[3])});
  }
  return cases;
}

std::string Placeholders(const std::string& s, const fs::path& tmp) {
  return Unescape(Replace(Replace(s, "{SRC}", kSource), "{TMP}", tmp.string()));
}

// What stands at each path under root: kind and, for files outside the
// output folder, content; the marker's name anywhere.
std::map<std::string, std::string> Inventory(const fs::path& root) {
  std::map<std::string, std::string> seen;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const fs::file_status st = it->symlink_status();
    std::string what = fs::is_symlink(st) ? "link to " + fs::read_symlink(it->path()).string()
                       : fs::is_fifo(st) ? "fifo"
                       : fs::is_character_file(st) ? "device"
                       : fs::is_directory(st) ? "folder"
                                               : "file " + ReadAll(it->path().string());
    seen[fs::relative(it->path(), root).string()] = what;
  }
  return seen;
}

class Hostile : public testing::TestWithParam<HostileCase> {};

TEST_P(Hostile, RunsNothingWritesOnlyItsOwnRegularFilesAndExitsAsItSays) {
  const HostileCase& c = GetParam();
  const fs::path tmp = fs::path(testing::TempDir()) / ("hostile_" + c.name);
  fs::remove_all(tmp);
  fs::create_directories(tmp / "out");
  std::ofstream(tmp / "target") << "the link's target\n";
  if (c.setup != "-") {
    std::stringstream setup(c.setup);
    for (std::string item; std::getline(setup, item, ',');) {
      const std::string kind = item.substr(0, item.find(':'));
      const std::string path = Placeholders(item.substr(item.find(':') + 1), tmp);
      if (kind == "link") {
        fs::create_symlink(tmp / "target", path);
      } else if (kind == "fifo") {
        ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << path;
      } else if (kind == "device") {
        if (::mknod(path.c_str(), S_IFCHR | 0644, makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
      } else if (kind == "copy") {
        const std::string from = path.substr(0, path.find('>'));
        fs::copy_file(from, path.substr(path.find('>') + 1));
      } else {
        FAIL() << c.name << ": unknown setup " << item;
      }
    }
  }
  std::map<std::string, std::string> before = Inventory(tmp);
  std::vector<std::string> words = SplitWords(Placeholders(c.args, tmp));
  words.insert(words.begin(), kExe);
  const Result r = RunProgram(words, tmp.string(), "", "", Bounds());
  ASSERT_NE(r.status, 137) << c.name << " ran past " << kSecondsBound << " s";
  EXPECT_EQ(r.status, c.status) << c.name << ": " << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
  const std::map<std::string, std::string> after = Inventory(tmp);
  for (const auto& [path, what] : after) {
    EXPECT_NE(fs::path(path).filename(), "PWNED") << c.name << ": something ran: " << path;
    const bool own = path.rfind("out/", 0) == 0;
    if (!own && path != "out") {
      EXPECT_EQ(what, before[path]) << c.name << ": " << path << " was written";
    }
  }
  for (const auto& [path, what] : before) {
    EXPECT_TRUE(after.count(path)) << c.name << ": " << path << " was removed";
    if (what.rfind("file ", 0) != 0 && what != "folder" && after.count(path)) {
      EXPECT_EQ(after.at(path), what) << c.name << ": " << path << " was replaced";
    }
  }
  EXPECT_FALSE(fs::exists(fs::path(kSource) / "PWNED")) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Hostile, testing::ValuesIn(LoadHostileCases()),
                         [](const testing::TestParamInfo<HostileCase>& info) { return info.param.name; });

// No source file of twbmr starts a shell: neither the C library's system() nor its pipe opener.
TEST(HostileCorpus, NoSourceFileStartsAShell) {
  const std::string calls[] = {std::string("std::") + "system(", std::string("po") + "pen("};
  for (const auto& e : fs::recursive_directory_iterator(kSource)) {
    const std::string path = e.path().string();
    const std::string ext = e.path().extension().string();
    if (path.find("/build") != std::string::npos || (ext != ".cc" && ext != ".h")) continue;
    const std::string text = ReadAll(path);
    for (const std::string& call : calls) EXPECT_EQ(text.find(call), std::string::npos) << path << " calls " << call;
  }
}

// Every input file of the corpus is exercised by a case, and no two cases
// share a name (their results would overwrite each other).
TEST(BadInputCorpus, EveryFileOfTheCorpusIsExercisedByACase) {
  const std::vector<Case> cases = LoadCases();
  const std::vector<HostileCase> hostile = LoadHostileCases();
  std::set<std::string> names;
  for (const HostileCase& c : hostile) EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
  for (const Case& c : cases) EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
  for (const auto& e : fs::directory_iterator(kSource + "/tests/bad_inputs")) {
    std::string file = e.path().filename().string();
    if (file == "cases.txt" || file == "hostile.txt") continue;
    // X_result.yaml is the identification result the job X.yaml reads.
    const std::size_t result = file.rfind("_result.yaml");
    if (result != std::string::npos && result + 12 == file.size()) file = file.substr(0, result) + ".yaml";
    const bool used = std::any_of(cases.begin(), cases.end(),
                                  [&](const Case& c) { return c.args.find("tests/bad_inputs/" + file) != std::string::npos; }) ||
                      std::any_of(hostile.begin(), hostile.end(), [&](const HostileCase& c) {
                        return (c.args + c.setup).find("tests/bad_inputs/" + file) != std::string::npos;
                      });
    EXPECT_TRUE(used) << file << " is in the corpus but no case runs it";
  }
}

}  // namespace
