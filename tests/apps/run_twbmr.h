// Running the twbmr executable from a test, as a user would, and without a
// shell: the arguments are an argument vector, as twbmr itself starts gnuplot.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace twbmr_test {

inline const std::string kExe = TWBMR_EXE;
inline const std::string kSource = TWBMR_SOURCE_DIR;

struct Result {
  int status;          // exit status, or 128 + signal
  std::string output;  // stdout and stderr together
};

// Words split at spaces; a word in double quotes keeps its spaces and any
// other character as it is (no escapes, no expansion).
inline std::vector<std::string> SplitWords(const std::string& args) {
  std::vector<std::string> words;
  std::string word;
  bool quoted = false, in_word = false;
  for (const char ch : args) {
    if (ch == '"') {
      quoted = !quoted;
      in_word = true;
    } else if (ch == ' ' && !quoted) {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += ch;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

struct Limits {
  long address_space_kib = 0;  // 0: no bound
  int seconds = 0;             // 0: no bound; past it the run is killed (exit 137)
};

// Runs `program words...` in cwd with stdout and stderr to the files out and
// err ("" for a pipe read into the result), under limits.
inline Result RunProgram(const std::vector<std::string>& words, const std::string& cwd, const std::string& out_file,
                         const std::string& err_file, Limits limits = {}) {
  int pipe_fds[2] = {-1, -1};
  if (out_file.empty() && ::pipe(pipe_fds) != 0) return {-1, "pipe failed"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, 0);
    const int out = out_file.empty() ? pipe_fds[1] : ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = err_file.empty() ? out : ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (limits.address_space_kib > 0) {
      const rlimit as{static_cast<rlim_t>(limits.address_space_kib) * 1024, static_cast<rlim_t>(limits.address_space_kib) * 1024};
      ::setrlimit(RLIMIT_AS, &as);
    }
    if (limits.seconds > 0) ::alarm(static_cast<unsigned>(limits.seconds));
    std::vector<char*> argv;
    for (const std::string& w : words) argv.push_back(const_cast<char*>(w.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  std::string output;
  if (out_file.empty()) {
    ::close(pipe_fds[1]);
    char buf[4096];
    for (ssize_t n; (n = ::read(pipe_fds[0], buf, sizeof buf)) != 0;) {
      if (n > 0) output.append(buf, static_cast<std::size_t>(n));
      else if (errno != EINTR) break;
    }
    ::close(pipe_fds[0]);
  }
  int rc = 0;
  while (::waitpid(pid, &rc, 0) < 0 && errno == EINTR) {
  }
  // An alarm's SIGALRM reads as a kill past the time bound, as `timeout -s KILL` did.
  const int status = WIFEXITED(rc) ? WEXITSTATUS(rc) : WTERMSIG(rc) == SIGALRM ? 137 : 128 + WTERMSIG(rc);
  return {status, output};
}

// Runs `twbmr ARGS` in the source tree (relative paths are the repository's).
inline Result RunTwbmr(const std::string& args) {
  std::vector<std::string> words = SplitWords(args);
  words.insert(words.begin(), kExe);
  return RunProgram(words, kSource, "", "");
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
