// One run at a time in an output folder: a second `twbmr tune` into the same
// --out would leave the gains of one run beside the figures of the other.
// The lock is flock(2) on DIR/.twbmr.lock, which the kernel releases when the
// holder exits however it ends (a SIGKILL included), so a stale file never
// blocks the next run.
#pragma once

#include <string>

namespace twbmr {

class FolderLock {
 public:
  // An InputError (exit 2) at once, naming the holder's process id, when
  // another run holds dir.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace twbmr
