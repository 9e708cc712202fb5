#include "apps/job_gains.h"

#include <iostream>

namespace twbmr {

void PrintJobWarnings(const Job& job) {
  for (const std::string& w : job.warnings) std::cerr << "twbmr: warning: " << w << "\n";
}

void AddIdentifiedOption(CLI::App* sub, std::string* file) {
  sub->add_option("--identified", *file,
                  "An identification result: its plant becomes the nominal one and its estimates the "
                  "uncertainty.identified distribution (robust costs and robustness draw from it)");
}

}  // namespace twbmr
