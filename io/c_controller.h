// The tuned controller as C source (`twbmr export --format c`): NAME.h and
// NAME.c, the whole sampled controller of docs/model.md §3 and §12 (tracking
// errors, backstepping, the FTSMC or HSMC law for u1, the SMC for u2, the
// boundary layer, the eps guard, the torque limit and the measurement
// filter) for one gain set, in C99 that also compiles as C++11. It needs
// nothing but <math.h>, allocates nothing and keeps no global state: all of
// a controller's memory is the NAME_state its caller owns.
#pragma once

#include <string>

#include "io/gain_export.h"

namespace twbmr {

enum class CPrecision { kDouble, kFloat };

// double or float; false for anything else.
bool ParseCPrecision(const std::string& text, CPrecision* out);
const char* CRealType(CPrecision precision);

struct CController {
  std::string header;  // NAME.h
  std::string source;  // NAME.c
};

// code with its $-words filled for the node and precision: $N the node,
// $R the real type, $sin( and the other <math.h> calls of that type. For
// code written beside the controller (a driver that calls it).
std::string FillCTemplate(const std::string& code, const std::string& name, CPrecision precision);

// The controller's two files. name must pass ExportNameProblem. Text from
// files (paths, the recorded cost) reaches them only inside comments, with
// control characters, `*/` and `??` broken.
CController FormatCController(const DeployedController& c, const std::string& name, CPrecision precision);

}  // namespace twbmr
