#include "base/program.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace twbmr {

ProgramResult RunProgram(const std::vector<std::string>& argv, const std::string& cwd, int log_fd) {
  ProgramResult result;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    result.problem = argv[0] + (rc == ENOENT ? std::string(" was not found on PATH")
                                             : std::string(" could not be started: ") + std::strerror(rc));
    return result;
  }
  result.started = true;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.problem = argv[0] + ": cannot wait for it: " + std::strerror(errno);
      return result;
    }
  }
  if (WIFEXITED(status)) {
    result.exit_status = WEXITSTATUS(status);
    // posix_spawnp reports a program it could not execute as exit 127.
    if (result.exit_status != 0) result.problem = argv[0] + " exited with status " + std::to_string(result.exit_status);
  } else {
    result.exit_status = 128 + WTERMSIG(status);
    result.problem = argv[0] + " was ended by signal " + std::to_string(WTERMSIG(status));
  }
  return result;
}

}  // namespace twbmr
