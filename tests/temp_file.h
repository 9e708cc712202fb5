// The tests' one way to hand a reader a file: text written to a fresh file
// under /tmp with a unique name ending in .yaml.
#pragma once

#include <stdlib.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace twbmr {

inline std::string WriteTemp(const std::string& text) {
  char name[] = "/tmp/twbmr_test_XXXXXX.yaml";
  const int fd = mkstemps(name, 5);
  std::ofstream(name) << text;
  ::close(fd);
  return name;
}

}  // namespace twbmr
