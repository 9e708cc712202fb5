// A folder of twbmr's own for a helper program's files (gnuplot's drawing,
// a compiled controller's check): DIR/PREFIX.XXXXXX made by mkdtemp (mode
// 0700, a name no one else holds), removed with what is left in it when the
// folder goes out of scope.
#pragma once

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "base/input_error.h"

namespace twbmr {

class PrivateFolder {
 public:
  PrivateFolder(const std::string& dir, const std::string& prefix) : path_(dir + "/" + prefix + ".XXXXXX") {
    if (::mkdtemp(path_.data()) == nullptr) {
      throw InputError(dir + ": cannot make a folder of twbmr's own here: " + std::strerror(errno));
    }
  }
  ~PrivateFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  const std::string& path() const { return path_; }
  std::string name() const { return std::filesystem::path(path_).filename().string(); }

 private:
  std::string path_;
};

}  // namespace twbmr
