// Text of files (paths, a recorded cost, scenario names) inside generated
// C and C++ code, where it may appear only as a comment or a string literal.
#pragma once

#include <string>

namespace twbmr {

// text for a /* */ or // comment: control characters become spaces, and a
// space breaks every `*/` (which would end a comment early), `/*` (which
// compilers warn about inside one) and `??` (a trigraph in C99 and C++11,
// where `??/` is a backslash that could splice the next line).
std::string CommentText(const std::string& text);

// text as a C++ string literal: quotes and backslashes escaped, every other
// byte outside printable ASCII, and '?', as a three-digit octal escape
// (which, unlike \x, cannot swallow the digits after it).
std::string CppStringLiteral(const std::string& text);

}  // namespace twbmr
