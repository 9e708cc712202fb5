// A gain set exported (twbmr export): as ROS 2 parameters, JSON, a C++
// header, or the whole controller in C; with check, the C code compiled and
// replayed against the simulator, open and closed loop. The exit status: 0
// written (and checked), 1 the check not met or the code not compiled, 3 no
// compiler started.
#pragma once

#include <string>

namespace twbmr {

struct ExportSpec {
  std::string gains;
  std::string format;
  std::string job;
  std::string plant;
  std::string identified;
  std::string node = "twbmr_controller";
  std::string out;
  std::string precision = "double";
  bool check = false;
  std::string cc;
};

int ExportGainSet(const ExportSpec& spec);

}  // namespace twbmr
