// The one error type for bad user input: it carries the location in its text,
// "file:line:col: key.path: problem, got X". Commands turn it into exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace twbmr {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace twbmr
