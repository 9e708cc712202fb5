#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/input_error.h"

namespace twbmr {

void MakeDirectories(const std::string& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the " + what + " directory: " + ec.message());
}

namespace {

const char* KindOf(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void RefuseKind(const std::string& path, mode_t mode) {
  throw InputError(path + ": " + KindOf(mode) +
                   " stands at this output path; twbmr writes only regular files, never through a link or "
                   "over a device: remove it or choose another path");
}

}  // namespace

void RequireRegularOrAbsent(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) RefuseKind(path, st.st_mode);
}

int OpenRegularFile(const std::string& path, int flags) {
  RequireRegularOrAbsent(path);
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ELOOP) RefuseKind(path, S_IFLNK);  // a link made after the check
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    RefuseKind(path, st.st_mode);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  const fs::path target(path_);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  RequireRegularOrAbsent(path_);
  tmp_ = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
  fd_ = mkstemp(tmp_.data());
  if (fd_ < 0) throw InputError(path_ + ": cannot write here: " + std::strerror(errno));
  // Readable like a file written by an ordinary open().
  ::fchmod(fd_, 0644);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_.c_str());
  }
}

void AtomicFile::Abandon(const std::string& problem) {
  const std::string why = std::strerror(errno);
  ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  throw InputError(path_ + ": " + problem + ": " + why);
}

void AtomicFile::Append(const char* data, std::size_t size) {
  if (!WriteAll(fd_, data, size)) Abandon("write failed");
}

void AtomicFile::Commit() {
  if (::fsync(fd_) != 0) Abandon("write failed");
  if (::close(fd_) != 0) {
    fd_ = -1;
    ::unlink(tmp_.c_str());
    throw InputError(path_ + ": write failed: " + std::strerror(errno));
  }
  fd_ = -1;
  try {
    RequireRegularOrAbsent(path_);  // rename would replace a link or a device made meanwhile
  } catch (...) {
    ::unlink(tmp_.c_str());
    throw;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp_.c_str());
    throw InputError(path_ + ": cannot replace the file: " + why);
  }
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.Append(text);
  file.Commit();
}

void CopyFileAtomically(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw InputError(from + ": cannot read: " + std::strerror(errno));
  WriteFileAtomically(to, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

}  // namespace twbmr
