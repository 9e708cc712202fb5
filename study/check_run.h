// A regression file checked (twbmr check): every record's values recomputed
// and compared, exit 1 on drift; with update, rewritten on purpose; with
// init, a record of a job (and gain set) added, recorded now.
#pragma once

#include <string>

namespace twbmr {

struct RegressionCheckSpec {
  std::string file;
  bool update = false;
  std::string init, gains, name;
};

int CheckRegressionFile(const RegressionCheckSpec& spec);

}  // namespace twbmr
