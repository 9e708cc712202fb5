// Two texts that must be equal (a regenerated file and the committed one):
// on a difference, the first line that differs, with its number, instead of
// both texts whole.
#pragma once

#include <algorithm>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace twbmr {

inline ::testing::AssertionResult SameText(const std::string& got, const std::string& want) {
  if (got == want) return ::testing::AssertionSuccess();
  std::istringstream a(got), b(want);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a || !more_b || la != lb) {
      return ::testing::AssertionFailure() << "first difference at line " << line << ":\n  got:  "
                                           << (more_a ? la : "(end of text)") << "\n  want: " << (more_b ? lb : "(end of text)");
    }
  }
}

}  // namespace twbmr
