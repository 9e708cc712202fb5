// Running the twbmr executable from a test, as a user would.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace twbmr_test {

inline const std::string kExe = TWBMR_EXE;
inline const std::string kSource = TWBMR_SOURCE_DIR;

struct Result {
  int status;          // exit status, or 128 + signal
  std::string output;  // stdout and stderr together
};

// Runs `twbmr ARGS` in the source tree (relative paths are the repository's).
inline Result RunTwbmr(const std::string& args) {
  const std::string cmd = "cd '" + kSource + "' && " + kExe + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int rc = pclose(pipe);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc), out};
}

// A folder path under the test's temporary directory, emptied of any earlier run.
inline std::string FreshDir(const std::string& name) {
  const std::string dir = testing::TempDir() + name;
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace twbmr_test
