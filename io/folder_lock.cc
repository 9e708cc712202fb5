#include "io/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "base/input_error.h"
#include "io/atomic_file.h"

namespace twbmr {

FolderLock::FolderLock(const std::string& dir) : path_(dir + "/.twbmr.lock") {
  fd_ = OpenRegularFile(path_, O_RDWR | O_CREAT);
  if (fd_ < 0) throw InputError(dir + ": cannot write in the output folder: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : std::string("?");
    throw InputError(dir + ": another twbmr run (process " + holder +
                     ") is writing into this folder; wait for it to end or choose another --out");
  }
  const std::string mine = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, mine.data(), mine.size(), 0) != static_cast<ssize_t>(mine.size())) {
    // The lock holds without the process id in it; only the message loses it.
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while held: the folder keeps only the run's results
  ::close(fd_);
}

}  // namespace twbmr
