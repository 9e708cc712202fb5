// Starting another program (gnuplot) without a shell: the program and its
// arguments are an argument vector, so no character of a path or a name is
// ever read as shell syntax.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct ProgramResult {
  bool started = false;  // false: not found on PATH, or the system refused to start it
  int exit_status = -1;  // its exit status, or 128 + the signal that ended it
  std::string problem;   // why it did not start or did not exit 0, in words
};

// Runs argv[0] (looked up on PATH) with argv, in the working directory cwd,
// its standard input from /dev/null, its standard output and error to the
// open file descriptor log_fd, and waits for it.
ProgramResult RunProgram(const std::vector<std::string>& argv, const std::string& cwd, int log_fd);

}  // namespace twbmr
