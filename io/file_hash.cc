#include "io/file_hash.h"

#include <cstdint>
#include <fstream>

#include <fmt/format.h>

namespace twbmr {

std::string HashFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c; in.get(c);) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

}  // namespace twbmr
