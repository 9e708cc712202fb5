// The commented job `twbmr template` prints: the paper's robot, controller
// and starting gains, a balancing scenario and one tuning stage, each key
// with its unit and meaning from the job reference (io/job_keys.h).
#pragma once

#include <string>

namespace twbmr {

std::string FormatJobTemplate();

}  // namespace twbmr
