// Writes a result file all or nothing: the text goes to a temporary file in
// the same directory, which is renamed over the target only when complete.
// twbmr writes only regular files of its own: a symlink, FIFO, device or
// folder at an output path is refused (InputError, exit 2) before anything
// is written, and no file is ever opened through a link.
#pragma once

#include <cstddef>
#include <string>

namespace twbmr {

// Throws InputError (exit 2) naming the path when the directory cannot be
// written, and leaves any earlier file at that path intact.
void WriteFileAtomically(const std::string& path, const std::string& text);

// Copies the file from to the path to, as WriteFileAtomically writes it.
void CopyFileAtomically(const std::string& from, const std::string& to);

// The same written piece by piece, for files too long to hold in memory (a
// run's CSV, written as it is simulated). The temporary file is removed
// unless Commit() ran: on an error, and on any other way out of the
// writer's scope (a run cut by SIGINT throws RunInterrupted through it).
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Append(const char* data, std::size_t size);
  void Append(const std::string& text) { Append(text.data(), text.size()); }
  // fsync, then rename over the path.
  void Commit();

 private:
  [[noreturn]] void Abandon(const std::string& problem);

  std::string path_, tmp_;
  int fd_ = -1;
};

// InputError naming the path and what stands there when something other
// than a regular file (a symlink, FIFO, device, socket or folder) is at
// path; nothing when the path is free or holds a regular file.
void RequireRegularOrAbsent(const std::string& path);

// open(2) of a regular file of twbmr's own with these flags (O_CREAT and
// O_TRUNC among them as needed): never through a symlink (O_NOFOLLOW), never
// blocking on a FIFO, and refused unless what it opened is a regular file.
// Returns -1 with errno set when the system refuses; throws InputError for
// what is not a regular file.
int OpenRegularFile(const std::string& path, int flags);

// Writes all of data to fd, again after EINTR (a signal arrived: SIGINT is
// how a run stops); false with errno set when the system refuses.
bool WriteAll(int fd, const char* data, std::size_t size);

// Creates dir and its parents; InputError "dir: cannot create the <what>
// directory: reason" when it cannot.
void MakeDirectories(const std::string& dir, const std::string& what);

}  // namespace twbmr
