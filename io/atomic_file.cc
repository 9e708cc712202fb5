#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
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

}  // namespace twbmr
