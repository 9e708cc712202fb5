// libFuzzer target: any bytes as a job file. The reader must accept the job or
// throw InputError; anything else (a crash, another exception, a sanitizer
// report) is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "base/input_error.h"
#include "io/job_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/twbmr_fuzz_job_" + std::to_string(getpid()) + ".yaml";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    twbmr::LoadJob(path);
  } catch (const twbmr::InputError&) {
  }
  return 0;
}
